#version 450
#extension GL_GOOGLE_include_directive : require
#include "depth_darkening.glsl"

// Horizontal half of the separable Gaussian, on linearised depth (the vertical half is in
// depth_darken.frag, which needs the blurred value only at its own pixel).
layout(set = 0, binding = 0) uniform sampler2D depth_buffer;

layout(location = 0) out float out_blurred;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int last = textureSize(depth_buffer, 0).x - 1;
  vec3 g = gaussian_start();
  float sum = scene_depth(texelFetch(depth_buffer, p, 0).r);
  float weights = 1.0;
  for (int i = 1; i <= dd.radius; ++i) {
    g.xy *= g.yz;
    float left = scene_depth(texelFetch(depth_buffer, ivec2(max(p.x - i, 0), p.y), 0).r);
    float right = scene_depth(texelFetch(depth_buffer, ivec2(min(p.x + i, last), p.y), 0).r);
    sum += (left + right) * g.x;
    weights += 2.0 * g.x;
  }
  out_blurred = sum / weights;
}
