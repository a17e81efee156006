// Sphere impostor, vertex stage: one eye-facing quad per sphere instance that holds its
// silhouette; the fragment stage ray-casts the true sphere inside it.
#version 330 core
layout(location = 0) in vec2 a_corner;           // quad corner in [-1, 1]^2
layout(location = 1) in vec4 a_centre_radius_m;  // world centre, radius
layout(location = 2) in vec3 a_colour;

uniform mat4 u_view;
uniform mat4 u_projection;
uniform float u_orthographic;  // 1: parallel rays along -z of the view
uniform vec3 u_offset_m;       // added to every centre (the beads move with the mesh)
uniform vec4 u_uniform_colour; // w = 1: every sphere in this colour (beads), else a_colour

out vec3 v_quad_view;          // the quad point, view space
flat out vec3 v_centre_view;
flat out float v_radius_m;
flat out vec3 v_colour;

void main() {
  vec3 centre = (u_view * vec4(a_centre_radius_m.xyz + u_offset_m, 1.0)).xyz;
  float r = a_centre_radius_m.w;
  // The quad faces the eye (perpendicular to the eye-to-centre axis w) through the sphere's
  // nearest point. The cone of rays tangent to the sphere (half-angle asin(r / D)) cuts that
  // plane in a circle of radius r sqrt((D - r) / (D + r)) < r, so a half-size of r holds the
  // whole silhouette at any angle off the view axis (parallel rays: exactly r).
  vec3 w = u_orthographic > 0.5 ? vec3(0.0, 0.0, -1.0) : normalize(centre);
  vec3 u = normalize(cross(w, abs(w.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 v = cross(u, w);
  vec3 quad = centre - r * w + 1.02 * r * (a_corner.x * u + a_corner.y * v);
  v_quad_view = quad;
  v_centre_view = centre;
  v_radius_m = r;
  v_colour = u_uniform_colour.w > 0.5 ? u_uniform_colour.rgb : a_colour;
  gl_Position = u_projection * vec4(quad, 1.0);
}
