// The woven sieve's triangle model (render/sieve_model.hpp): a closed surface wound outwards,
// which is what lets the renderer cull its back faces, and a centre line followed closely
// enough that the picture does not show the chords.
#include "render/sieve_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "render_fixtures.hpp"

namespace sievelab {
namespace {

Eigen::Vector3f vertex(const TriangleMesh& m, std::uint32_t i) {
  return {m.vertices[6 * i], m.vertices[6 * i + 1], m.vertices[6 * i + 2]};
}

// Every edge of a closed surface is shared by exactly two triangles that run along it in
// opposite directions (consistent winding). Vertices are compared by position: a cap's ring
// repeats the tube's last ring with other normals.
// Both tessellations the renderer uses (wire_detail_for).
const WireDetail kDetails[] = {wire_detail_for(100), wire_detail_for(1)};

TEST(SieveModel, WovenTubesAreClosedAndConsistentlyWound) {
  for (const WireDetail detail : kDetails) {
    SCOPED_TRACE(testing::Message() << detail.sides << " sides");
    const SieveModel model = build_sieve_model(test::paper_mesh(MeshKind::woven), 0.1, detail);
    ASSERT_TRUE(model.closed);
    const TriangleMesh& m = model.surface;
    ASSERT_GT(m.indices.size(), 0u);
    using Key = std::array<float, 3>;
    std::map<std::pair<Key, Key>, int> directed;  // edge from -> to, by position
    const auto key = [&](std::uint32_t i) {
      const Eigen::Vector3f p = vertex(m, i);
      return Key{p.x(), p.y(), p.z()};
    };
    for (std::size_t t = 0; t < m.indices.size(); t += 3)
      for (int e = 0; e < 3; ++e) ++directed[{key(m.indices[t + e]), key(m.indices[t + (e + 1) % 3])}];
    int open = 0, doubled = 0;
    for (const auto& [edge, count] : directed) {
      doubled += count != 1;
      const auto back = directed.find({edge.second, edge.first});
      open += back == directed.end() || back->second != 1;
    }
    EXPECT_EQ(doubled, 0) << "edges run twice the same way: inconsistent winding";
    EXPECT_EQ(open, 0) << "edges without their opposite: the surface is not closed";
  }
}

// Counter-clockwise seen from outside: each triangle's winding normal points away from the
// solid, i.e. agrees with the vertices' outward normals (sides and caps alike).
TEST(SieveModel, WovenTubesWindOutwards) {
  for (const WireDetail detail : kDetails) {
    SCOPED_TRACE(testing::Message() << detail.sides << " sides");
    const SieveModel model = build_sieve_model(test::paper_mesh(MeshKind::woven), 0.1, detail);
    const TriangleMesh& m = model.surface;
    int inward = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
      const Eigen::Vector3f n = (vertex(m, b) - vertex(m, a)).cross(vertex(m, c) - vertex(m, a));
      const Eigen::Vector3f outward(m.vertices[6 * a + 3], m.vertices[6 * a + 4], m.vertices[6 * a + 5]);
      inward += n.dot(outward) <= 0;
    }
    EXPECT_EQ(inward, 0);
  }
}

// The tube follows the woven centre line (core/mesh/mesh.hpp, Eqs. 15-16): the middle of every
// side edge along a wire lies within a tenth of the crimp amplitude p of the tube's surface
// around the true line (a sine's chords, 8 to a wavelength, stray from it by p (1 - cos(pi/8)) =
// 0.076 p; 4 to a wavelength would stray by 0.29 p); with the thin wires' detail, 6 to a
// wavelength, within 0.15 p (p (1 - cos(pi/6)) = 0.134 p).
TEST(SieveModel, WovenTubesFollowTheCentreLine) {
  for (const WireDetail detail : kDetails) {
    SCOPED_TRACE(testing::Message() << detail.samples_per_pitch << " samples per pitch");
    const double tolerance = detail.samples_per_pitch >= 4 ? 0.1 : 0.15;
    const MeshGeometry g = test::paper_mesh(MeshKind::woven);
    const SieveModel model = build_sieve_model(g, 0.1, detail);
    const TriangleMesh& m = model.surface;
    const double r = g.wire_m / 2;
    const auto normal = [&](std::uint32_t i) {
      return Eigen::Vector3f(m.vertices[6 * i + 3], m.vertices[6 * i + 4], m.vertices[6 * i + 5]);
    };
    double worst = 0;
    int edges = 0;
    for (std::size_t t = 0; t < m.indices.size(); t += 3) {
      const std::uint32_t a = m.indices[t], c = m.indices[t + 2];
      // a side edge along an x-wire: both ends at the same angle round it (normals alike and
      // across x; not along y either, as the caps of the y-wires face)
      if (normal(a).dot(normal(c)) < 0.95f || std::abs(normal(a).x()) > 0.5f || std::abs(normal(a).y()) > 0.95f) continue;
      const Eigen::Vector3f p = vertex(m, a), q = vertex(m, c);
      if (std::abs(p.x() - q.x()) < 1e-5f) continue;  // along y: a y-wire
      const Eigen::Vector3d mid = (0.5f * (p + q)).cast<double>();
      const int index = static_cast<int>(std::floor(mid.y() / g.pitch_m));
      const double y0 = (index + 0.5) * g.pitch_m;
      double nearest = INFINITY;  // distance to the centre line, by a fine search along it
      for (int k = -400; k <= 400; ++k) {
        const double kappa = mid.x() + 2 * r * k / 400.0;
        nearest = std::min(nearest, std::hypot(mid.x() - kappa, mid.y() - y0, mid.z() - woven_centre_z_m(g, 0, index, kappa)));
      }
      worst = std::max(worst, std::abs(nearest - r));
      ++edges;
    }
    EXPECT_GT(edges, 1000);
    EXPECT_LT(worst, tolerance * g.wave_amplitude_m) << "worst distance from the tube's surface " << worst << " m over " << edges
                                                     << " edges; crimp amplitude " << g.wave_amplitude_m << " m";
  }
}

// The detail follows the wires' size on screen: the fine one from 6 px up, the coarse one
// (fewer sides and samples) below.
TEST(SieveModel, WireDetailIsFinerForThickerWires) {
  const WireDetail fine = wire_detail_for(6), coarse = wire_detail_for(5.9);
  EXPECT_EQ(fine.sides, 8);
  EXPECT_EQ(fine.samples_per_pitch, 4);
  EXPECT_LT(coarse.sides, fine.sides);
  EXPECT_LT(coarse.samples_per_pitch, fine.samples_per_pitch);
  const MeshGeometry g = test::paper_mesh(MeshKind::woven);
  EXPECT_LT(build_sieve_model(g, 0.1, coarse).surface.indices.size(), build_sieve_model(g, 0.1, fine).surface.indices.size());
}

}  // namespace
}  // namespace sievelab
