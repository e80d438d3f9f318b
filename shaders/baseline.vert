#version 450
// Bare baseline for tests/bench/bench_render.cpp: same vertex layout as mesh.vert,
// one matrix, fixed light. Nothing else.
layout(push_constant) uniform Constants { mat4 mvp; } pc;

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;

layout(location = 0) out vec3 v_normal;

void main() {
  v_normal = in_normal;
  gl_Position = pc.mvp * vec4(in_position, 1.0);
}
