#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec4 in_colour;

layout(location = 0) out vec4 v_colour;

void main() {
  v_colour = in_colour;
  gl_PointSize = frame.params.y;
  gl_Position = frame.view_proj * vec4(pull_towards_eye(in_position), 1.0);
}
