// 2D primitives of the plots (lines as thin quads, rectangles, glyph quads) in pixels,
// origin at the top-left corner, y down (as ImGui's ImDrawList).
#version 330 core
layout(location = 0) in vec2 a_position_px;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in vec4 a_colour;

uniform vec2 u_viewport_px;

out vec2 v_uv;
out vec4 v_colour;

void main() {
  v_uv = a_uv;
  v_colour = a_colour;
  vec2 ndc = vec2(2.0 * a_position_px.x / u_viewport_px.x - 1.0, 1.0 - 2.0 * a_position_px.y / u_viewport_px.y);
  gl_Position = vec4(ndc, 0.0, 1.0);
}
