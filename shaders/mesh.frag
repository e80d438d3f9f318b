#version 450

layout(set = 0, binding = 1) uniform sampler2D base_colour;
// A separate pipeline for textured items: CPU rasterisers run both sides of a uniform
// branch, and without the texture the uv varying is dropped at link time.
layout(constant_id = 0) const bool textured = false;

layout(location = 0) in vec3 v_colour;
layout(location = 1) in vec2 v_uv;

layout(location = 0) out vec4 out_colour;

void main() {
  vec3 colour = v_colour;
  if (textured) colour *= texture(base_colour, v_uv).rgb;
  out_colour = vec4(colour, 1.0);
}
