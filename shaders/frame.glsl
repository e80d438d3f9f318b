// Shared by every shader: the per-frame uniform block (std140; mirrors FrameUniforms in renderer.cpp).
layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 eye;           // xyz: eye position, w: 1 when orthographic
  vec4 forward;       // xyz: view direction, w: fraction of the eye distance lines are pulled forward
  vec4 light_dir;     // xyz: unit vector towards the light
  vec4 light_colour;
  vec4 sky_colour;
  vec4 ground_colour;
  vec4 grid_minor;
  vec4 grid_major;
  vec4 grid;          // x: spacing, y: major every, z: half extent
  vec4 grid_centre;   // xyz: centre of the grid square, w: camera distance
  vec4 viewport;      // xy: size in pixels, z: point size
} frame;

// Moves a point towards the eye so edges and lines win the depth test against the
// surfaces they lie on, without moving them on screen.
vec3 pull_towards_eye(vec3 world) {
  if (frame.eye.w > 0.5) return world - frame.forward.xyz * (frame.forward.w * frame.grid_centre.w);
  return frame.eye.xyz + (world - frame.eye.xyz) * (1.0 - frame.forward.w);
}
