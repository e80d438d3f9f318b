#version 450

// Depth-only draws (no colour attachment writes).
void main() {}
