// Per draw item (push constants, 128 bytes; mirrors ObjectConstants in renderer.cpp).
layout(push_constant) uniform Object {
  mat4 model;
  vec4 colour;
  vec4 normal0;  // xyz: normal matrix column 0, w: 1 when the base-colour texture is used
  vec4 normal1;
  vec4 normal2;
} object;
