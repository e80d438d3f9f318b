#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_colour;
layout(location = 3) in vec2 in_uv;

layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
layout(location = 2) out vec4 v_colour;
layout(location = 3) out vec2 v_uv;

void main() {
  vec4 world = object.model * vec4(in_position, 1.0);
  v_world = world.xyz;
  v_normal = mat3(object.normal0.xyz, object.normal1.xyz, object.normal2.xyz) * in_normal;
  v_colour = in_colour * object.colour;
  v_uv = in_uv;
  gl_Position = frame.view_proj * world;
}
