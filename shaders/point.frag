#version 450

layout(location = 0) in vec4 v_colour;
layout(location = 0) out vec4 out_colour;

void main() {
  // Round points with a dark rim, readable on any background.
  vec2 p = gl_PointCoord * 2.0 - 1.0;
  float r = dot(p, p);
  if (r > 1.0) discard;
  out_colour = r > 0.55 ? vec4(v_colour.rgb * 0.35, v_colour.a) : v_colour;
}
