// Per draw item (push constants, 128 bytes; mirrors ObjectConstants in renderer.cpp).
// Everything is given in the item's model space, so a vertex needs one matrix product.
layout(push_constant) uniform Object {
  mat4 model_view_proj;
  vec4 colour;
  vec4 normal0;  // xyz: normal matrix column 0 (model -> world); w: eye.x in model space
  vec4 normal1;  // w: eye.y
  vec4 normal2;  // w: eye.z  (orthographic: the direction towards the eye instead)
} object;

vec3 model_space_eye() { return vec3(object.normal0.w, object.normal1.w, object.normal2.w); }

// Moves a model-space point towards the eye so edges and lines win the depth test against
// the surfaces they lie on, without moving them on screen (affine maps keep this relation).
vec3 pull_towards_eye_model(vec3 p) {
  if (frame.eye.w > 0.5) return p + model_space_eye() * (frame.forward.w * frame.params.x);
  return model_space_eye() + (p - model_space_eye()) * (1.0 - frame.forward.w);
}
