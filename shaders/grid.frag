#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"

layout(location = 0) in vec3 v_world;
layout(location = 0) out vec4 out_colour;

// Coverage of the nearest grid line, one pixel wide whatever the distance.
float line_coverage(vec2 coord) {
  vec2 width = fwidth(coord);
  vec2 g = abs(fract(coord - 0.5) - 0.5) / max(width, vec2(1e-6));
  // Lines closer together than a few pixels turn into noise: fade them out.
  float density_fade = 1.0 - smoothstep(0.15, 0.4, max(width.x, width.y));
  return (1.0 - min(min(g.x, g.y), 1.0)) * density_fade;
}

void main() {
  vec2 p = v_world.xz;
  float minor = line_coverage(p / frame.grid.x);
  float major = line_coverage(p / (frame.grid.x * frame.grid.y));
  vec4 colour = vec4(frame.grid_minor.rgb, frame.grid_minor.a * minor);
  if (major * frame.grid_major.a > colour.a) colour = vec4(frame.grid_major.rgb, frame.grid_major.a * major);

  // World axes: x in red (along z = 0), z in blue (along x = 0).
  vec2 w = max(fwidth(p), vec2(1e-6));
  float x_axis = 1.0 - min(abs(p.y) / w.y / 1.5, 1.0);
  float z_axis = 1.0 - min(abs(p.x) / w.x / 1.5, 1.0);
  if (x_axis > colour.a) colour = vec4(0.75, 0.2, 0.2, x_axis);
  if (z_axis > colour.a) colour = vec4(0.2, 0.3, 0.8, z_axis);

  float fade = 1.0 - smoothstep(0.6, 1.0, length(p - frame.grid_centre.xz) / frame.grid.z);
  colour.a *= fade;
  if (colour.a < 0.004) discard;
  out_colour = colour;
}
