#include "render/aperture_marks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace sievelab {
namespace {

// The part of `poly` on the left of the directed edge a -> b.
Polygon2 clip_by_edge(const Polygon2& poly, std::array<float, 2> a, std::array<float, 2> b) {
  const auto side = [&](const std::array<float, 2>& p) {
    return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
  };
  Polygon2 out;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const auto& p = poly[k];
    const auto& q = poly[(k + 1) % poly.size()];
    const float sp = side(p), sq = side(q);
    if (sp >= 0) out.push_back(p);
    if ((sp >= 0) != (sq >= 0)) {
      const float t = sp / (sp - sq);
      out.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  return out;
}

}  // namespace

Polygon2 square_in_disc(float x_m, float y_m, float side_m, float radius_m) {
  const float h = side_m / 2;
  Polygon2 poly{{x_m - h, y_m - h}, {x_m + h, y_m - h}, {x_m + h, y_m + h}, {x_m - h, y_m + h}};
  // Wholly inside (the farthest corner within the inscribed polygon's inner radius): as it is.
  constexpr int kSides = 96;
  const float inner = radius_m * static_cast<float>(std::cos(std::numbers::pi / kSides));
  const float far_x = std::abs(x_m) + h, far_y = std::abs(y_m) + h;
  if (far_x * far_x + far_y * far_y <= inner * inner) return poly;
  for (int k = 0; k < kSides && !poly.empty(); ++k) {
    const double a0 = 2 * std::numbers::pi * k / kSides, a1 = 2 * std::numbers::pi * (k + 1) / kSides;
    poly = clip_by_edge(poly, {radius_m * static_cast<float>(std::cos(a0)), radius_m * static_cast<float>(std::sin(a0))},
                        {radius_m * static_cast<float>(std::cos(a1)), radius_m * static_cast<float>(std::sin(a1))});
  }
  return poly.size() >= 3 ? poly : Polygon2{};
}

void append_prism(TriangleMesh& mesh, const Polygon2& footprint, float z0_m, float z1_m) {
  const std::size_t n = footprint.size();
  if (n < 3) return;
  for (const auto& [z, normal_z] : {std::pair{z1_m, 1.0f}, std::pair{z0_m, -1.0f}}) {
    const Eigen::Vector3f normal(0, 0, normal_z);
    const std::uint32_t first = mesh.add_vertex({footprint[0][0], footprint[0][1], z}, normal);
    for (std::size_t k = 1; k < n; ++k) mesh.add_vertex({footprint[k][0], footprint[k][1], z}, normal);
    for (std::uint32_t k = 1; k + 1 < n; ++k) mesh.add_triangle(first, first + k, first + k + 1);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const auto& p = footprint[k];
    const auto& q = footprint[(k + 1) % n];
    const Eigen::Vector3f normal = Eigen::Vector3f(q[1] - p[1], p[0] - q[0], 0).normalized();
    const std::uint32_t a = mesh.add_vertex({p[0], p[1], z0_m}, normal);
    const std::uint32_t b = mesh.add_vertex({q[0], q[1], z0_m}, normal);
    const std::uint32_t c = mesh.add_vertex({q[0], q[1], z1_m}, normal);
    const std::uint32_t d = mesh.add_vertex({p[0], p[1], z1_m}, normal);
    mesh.add_triangle(a, b, c);
    mesh.add_triangle(a, c, d);
  }
}

std::array<float, 2> aperture_mark_span_m(const MeshGeometry& mesh) {
  const float half_tall = static_cast<float>(mesh.aperture_m) / 4;
  float bottom = std::isfinite(mesh.bottom_z_m) ? static_cast<float>(mesh.bottom_z_m) : -half_tall;
  float top = std::isfinite(mesh.top_z_m) ? static_cast<float>(mesh.top_z_m) : half_tall;
  bottom = std::min(bottom, -half_tall);
  top = std::max(top, half_tall);
  return {bottom, top};
}

}  // namespace sievelab
