// Shared by every shader: the per-frame uniform block (std140; mirrors FrameUniforms in renderer.cpp).
layout(set = 0, binding = 0) uniform Frame {
  mat4 view_proj;
  vec4 eye;           // xyz: eye position, w: 1 when orthographic
  vec4 forward;       // xyz: view direction, w: fraction of the eye distance lines are pulled forward
  vec4 light_dir;     // xyz: unit vector towards the light
  vec4 light_colour;
  vec4 sky_colour;
  vec4 ground_colour;
  vec4 params;        // x: camera distance, y: point size in pixels
} frame;

// Moves a point towards the eye so edges and lines win the depth test against the
// surfaces they lie on, without moving them on screen.
vec3 pull_towards_eye(vec3 world) {
  if (frame.eye.w > 0.5) return world - frame.forward.xyz * (frame.forward.w * frame.params.x);
  return frame.eye.xyz + (world - frame.eye.xyz) * (1.0 - frame.forward.w);
}
