#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(location = 0) in vec3 in_position;

layout(location = 0) out vec4 v_colour;

void main() {
  v_colour = object.colour;
  gl_Position = object.model_view_proj * vec4(pull_towards_eye_model(in_position), 1.0);
}
