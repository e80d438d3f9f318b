#version 450
#extension GL_GOOGLE_include_directive : require
#include "depth_darkening.glsl"

// Vertical half of the Gaussian, then the unsharp mask of the depth buffer (Luft et al.
// 2006): dD = G*D - D is negative just behind a nearer edge. The output is a factor the
// blend multiplies into the image, so the colour never has to be read or copied.
layout(set = 0, binding = 0) uniform sampler2D depth_buffer;
layout(set = 0, binding = 1) uniform sampler2D blurred_rows;

layout(location = 0) out vec4 out_factor;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  int last = textureSize(blurred_rows, 0).y - 1;
  vec3 g = gaussian_start();
  float sum = texelFetch(blurred_rows, p, 0).r;
  float weights = 1.0;
  for (int i = 1; i <= dd.radius; ++i) {
    g.xy *= g.yz;
    float up = texelFetch(blurred_rows, ivec2(p.x, max(p.y - i, 0)), 0).r;
    float down = texelFetch(blurred_rows, ivec2(p.x, min(p.y + i, last)), 0).r;
    sum += (up + down) * g.x;
    weights += 2.0 * g.x;
  }
  float d = texelFetch(depth_buffer, p, 0).r;
  float delta = sum / weights - scene_depth(d);
  float darkening = min(dd.strength * max(-delta, 0.0), dd.max_darkening);
  // Nothing was drawn where the depth is still the clear value.
  if (d >= 1.0 && dd.darken_background < 0.5) darkening = 0.0;
  out_factor = vec4(vec3(1.0 - darkening), 1.0);
}
