// Triangle meshes (wires, bars, floor, column wall, aperture highlights) in world metres.
#version 330 core
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec3 a_normal;

uniform mat4 u_model;          // the vibration displacement of mesh and column
uniform mat4 u_view;
uniform mat4 u_projection;
// The side cut, a plane in view space: clipped here (GL_CLIP_DISTANCE0), not discarded per
// fragment, because a shader that may discard has its depth test after shading under a
// software renderer: every hidden fragment of the sieve's wires would be shaded.
uniform vec4 u_clip_view;

out vec3 v_view;
out vec3 v_normal_view;

void main() {
  vec4 view = u_view * u_model * vec4(a_position_m, 1.0);
  v_view = view.xyz;
  v_normal_view = mat3(u_view) * mat3(u_model) * a_normal;  // rigid motions only
  gl_Position = u_projection * view;
  gl_ClipDistance[0] = dot(u_clip_view, view);
}
