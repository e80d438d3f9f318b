#version 450

layout(location = 0) in vec3 v_normal;
layout(location = 0) out vec4 out_colour;

void main() {
  float d = max(dot(normalize(v_normal), normalize(vec3(0.4, 1.0, 0.6))), 0.0);
  out_colour = vec4(vec3(0.3 + 0.6 * d), 1.0);
}
