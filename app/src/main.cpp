#include <cstdio>
int main() { std::puts("archcollage: under construction"); return 0; }
