#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) out vec3 v_world;

// One square on the ground plane y = 0, two triangles, no vertex buffer.
const vec2 corners[6] = vec2[](vec2(-1, -1), vec2(1, -1), vec2(1, 1), vec2(-1, -1), vec2(1, 1), vec2(-1, 1));

void main() {
  vec2 c = corners[gl_VertexIndex] * frame.grid.z + frame.grid_centre.xz;
  v_world = vec3(c.x, 0.0, c.y);
  gl_Position = frame.view_proj * vec4(v_world, 1.0);
}
