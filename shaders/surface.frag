#version 330 core
in vec3 v_view;
in vec3 v_normal_view;

uniform vec4 u_colour;
uniform float u_lit;           // 0: flat colour (highlights), 1: shaded
uniform float u_orthographic;
uniform vec3 u_light_view;

out vec4 o_colour;

#include "lighting.glsl"

void main() {
  vec3 to_eye = u_orthographic > 0.5 ? vec3(0.0, 0.0, 1.0) : normalize(-v_view);
  vec3 normal = normalize(v_normal_view);
  if (dot(normal, to_eye) < 0.0) normal = -normal;  // two-sided: the column is seen from inside
  vec3 colour = u_lit > 0.5 ? shade(u_colour.rgb, normal, to_eye, u_light_view) : u_colour.rgb;
  o_colour = vec4(colour, u_colour.a);
}
