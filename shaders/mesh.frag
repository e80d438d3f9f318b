#version 450
#extension GL_GOOGLE_include_directive : require
#include "frame.glsl"
#include "object.glsl"

layout(set = 0, binding = 1) uniform sampler2D base_colour;

layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 2) in vec4 v_colour;
layout(location = 3) in vec2 v_uv;

layout(location = 0) out vec4 out_colour;

void main() {
  // Imported models often lack normals: fall back to the face normal.
  vec3 n = dot(v_normal, v_normal) > 1e-12 ? normalize(v_normal) : normalize(cross(dFdx(v_world), dFdy(v_world)));
  vec3 to_eye = frame.eye.w > 0.5 ? -frame.forward.xyz : frame.eye.xyz - v_world;
  // Two-sided lighting: winding in architectural models is unreliable.
  if (dot(n, to_eye) < 0.0) n = -n;

  vec4 base = v_colour;
  if (object.normal0.w > 0.5) base *= texture(base_colour, v_uv);

  float diffuse = max(dot(n, frame.light_dir.xyz), 0.0);
  vec3 ambient = mix(frame.ground_colour.rgb, frame.sky_colour.rgb, n.y * 0.5 + 0.5);
  out_colour = vec4(base.rgb * (ambient + frame.light_colour.rgb * diffuse), base.a);
}
