// The marks of blocked apertures, as CPU-side triangles in the mesh frame (sieve_model.hpp):
// a flat-topped prism filling the opening through the sieve's thickness, so that it reads
// from above (the top view's blocking map), aside (the side view, where a flat square is seen
// edge-on) and obliquely; its footprint is clipped to the column's circle.
#pragma once
#include <array>
#include <vector>

#include "render/sieve_model.hpp"

namespace sievelab {

using Polygon2 = std::vector<std::array<float, 2>>;  // convex, counter-clockwise

// The square of side side_m centred on (x, y), cut to the disc of radius_m about the axis
// (Sutherland & Hodgman, "Reentrant polygon clipping", CACM 1974, against a 96-gon inscribed
// in the circle); empty when they do not overlap.
Polygon2 square_in_disc(float x_m, float y_m, float side_m, float radius_m);

// A prism over `footprint` from z0_m to z1_m: the top face, the bottom face and the walls.
void append_prism(TriangleMesh& mesh, const Polygon2& footprint, float z0_m, float z1_m);

// Where an aperture's mark lies in z (mesh frame): through the sieve's thickness, at least
// half an aperture tall so that the side view shows it.
std::array<float, 2> aperture_mark_span_m(const MeshGeometry& mesh);

}  // namespace sievelab
