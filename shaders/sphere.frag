// Sphere impostor, fragment stage: intersect the eye ray with the sphere, shade the hit and
// write its true depth so that spheres cut each other, the mesh and the column correctly.
// The side cut is applied to whole spheres (by their centres, on the CPU), not per fragment:
// a sphere cut open would show as a ring.
#version 330 core
in vec3 v_quad_view;
flat in vec3 v_centre_view;
flat in float v_radius_m;
flat in vec3 v_colour;

uniform mat4 u_projection;
uniform float u_orthographic;
uniform vec3 u_light_view;     // unit vector towards the light, view space

out vec4 o_colour;

#include "lighting.glsl"

void main() {
  vec3 origin = u_orthographic > 0.5 ? vec3(v_quad_view.xy, 0.0) : vec3(0.0);
  vec3 direction = u_orthographic > 0.5 ? vec3(0.0, 0.0, -1.0) : normalize(v_quad_view);
  // |origin + t direction - centre|^2 = r^2, direction a unit vector
  vec3 oc = origin - v_centre_view;
  float b = dot(oc, direction);
  float c = dot(oc, oc) - v_radius_m * v_radius_m;
  float discriminant = b * b - c;
  if (discriminant < 0.0) discard;
  float t = -b - sqrt(discriminant);
  vec3 hit = origin + t * direction;
  vec3 normal = (hit - v_centre_view) / v_radius_m;
  o_colour = vec4(shade(v_colour, normal, -direction, u_light_view), 1.0);
  vec4 clip = u_projection * vec4(hit, 1.0);
  gl_FragDepth = 0.5 * (clip.z / clip.w) + 0.5;  // default glDepthRange(0, 1)
}
