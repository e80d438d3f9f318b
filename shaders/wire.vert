#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(location = 0) in vec3 in_position;

layout(location = 0) out vec4 v_colour;

void main() {
  vec3 world = (object.model * vec4(in_position, 1.0)).xyz;
  v_colour = object.colour;
  gl_Position = frame.view_proj * vec4(pull_towards_eye(world), 1.0);
}
