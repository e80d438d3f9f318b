// Shared by the depth-darkening passes (push constants; mirrors DarkeningConstants in
// depth_darkening.cpp).
layout(push_constant) uniform Darkening {
  float near_plane;
  float far_plane;
  float orthographic;      // 1: depth is already linear in view distance
  float depth_min;         // view distance of the scene's nearest point
  float inv_depth_extent;  // 1 / (farthest - nearest)
  float sigma;             // of the Gaussian, pixels
  float strength;
  float max_darkening;
  int radius;              // taps each side of the centre
  float darken_background; // 1: the background is darkened too
} dd;

// Depth-buffer value -> view distance, scaled to the scene's depth range. The background
// (cleared to the far plane) lands at 1 with the scene's farthest point.
float scene_depth(float d) {
  float z = dd.orthographic > 0.5 ? mix(dd.near_plane, dd.far_plane, d)
                                  : dd.near_plane * dd.far_plane / (dd.far_plane - d * (dd.far_plane - dd.near_plane));
  return clamp((z - dd.depth_min) * dd.inv_depth_extent, 0.0, 1.0);
}

// Gaussian weights by the incremental recurrence g(i+1) = g(i) * r(i), r(i+1) = r(i) * c:
// no exp() per tap, which a CPU device would pay per pixel.
vec3 gaussian_start() {
  float c = exp(-0.5 / (dd.sigma * dd.sigma));
  return vec3(1.0, c, c * c);
}
