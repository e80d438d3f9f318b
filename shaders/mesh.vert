#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_colour;
layout(location = 3) in vec2 in_uv;

layout(location = 0) out vec3 v_colour;  // lit colour
layout(location = 1) out vec2 v_uv;

// depth_only.vert must cover the same samples (the back-to-front depth reset): see there.
precise gl_Position;

// Lighting is per vertex: exact for flat faces (most of architecture), close for smooth
// ones with diffuse-only light, and it keeps varyings to a minimum, which is what
// triangle set-up on CPU rasterisers pays for.
void main() {
  vec3 to_eye = frame.eye.w > 0.5 ? model_space_eye() : model_space_eye() - in_position;
  // Two-sided lighting: winding in architectural models is unreliable. The side test is
  // done in model space (the sign survives the transform); on a flat face every vertex
  // agrees on it, so the flip is exact there.
  float side = dot(in_normal, to_eye) < 0.0 ? -1.0 : 1.0;
  vec3 n = normalize(mat3(object.normal0.xyz, object.normal1.xyz, object.normal2.xyz) * in_normal) * side;
  float diffuse = max(dot(n, frame.light_dir.xyz), 0.0);
  vec3 ambient = mix(frame.ground_colour.rgb, frame.sky_colour.rgb, n.y * 0.5 + 0.5);
  v_colour = (in_colour * object.colour).rgb * (ambient + frame.light_colour.rgb * diffuse);
  v_uv = in_uv;
  gl_Position = object.model_view_proj * vec4(in_position, 1.0);
}
