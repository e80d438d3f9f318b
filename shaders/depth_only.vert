#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(location = 0) in vec3 in_position;

// Must cover exactly the samples mesh.vert covers (the back-to-front depth reset): the
// same expression, `precise` in both (no contraction into fused multiply-adds), so the
// positions are bit-identical. (`invariant` would say it directly, but the validation
// layer's SPIR-V checker rejects the decoration on gl_PerVertex members.)
precise gl_Position;

void main() { gl_Position = object.model_view_proj * vec4(in_position, 1.0); }
