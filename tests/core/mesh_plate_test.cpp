// Plate mesh contacts (core/mesh/plate_mesh.cpp): one contact on the flat top face wherever it
// is pressed, continuous overlap across a hole's rim, a continuous load near the hole corners
// (no double counting where the two rim contacts merge into one patch), and separate contacts
// where the patches really are separate.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace sievelab {
namespace {

MeshGeometry paper_plate() {
  MeshSection m;
  m.kind = MeshKind::plate;  // w = 8.5 mm, bars d_m = 2.125 mm wide and thick
  return make_mesh_geometry(m, 0.1);
}

// The Hertz load the contacts carry, up to the constant 4/3 E*: sum of sqrt(R*) delta^(3/2) n.
Vec3 hertz_load(const MeshContact* c, int n) {
  Vec3 f(0, 0, 0);
  for (int k = 0; k < n; ++k) f += std::sqrt(c[k].hertz_radius_m) * std::pow(c[k].overlap_m, 1.5) * c[k].normal;
  return f;
}

// Pressed onto the top face anywhere over the solid — mid-bar, a bar crossing, a hair outside a
// hole's rim, at a hole's corner — the sphere has exactly one contact: normal +z exactly,
// overlap exact to 1e-15 m (one subtraction of mm-scale numbers), R* = r (a plane).
TEST(PlateMesh, PressedFlatOnTheTopFaceIsExactlyOneContact) {
  const MeshGeometry g = paper_plate();
  const double a = 0.5 * g.aperture_m, h = 0.5 * g.wire_m, P = g.pitch_m, r = 3.5e-3;
  const std::vector<Vec3> spots = {
      {0.5 * P, 0.0, 0}, {0.5 * P, 0.5 * P, 0}, {a + 1e-9, 0.0, 0}, {a, a, 0},
      {a + 1e-6, a - 1e-6, 0}, {-a, 3 * P + a, 0}, {2 * P + 0.5 * P, -P + a + 1e-7, 0}};
  MeshContact out[kMaxMeshContacts];
  std::uint64_t face_id = 0;
  for (const Vec3& s : spots) {
    const int n = mesh_contacts(g, Vec3(s.x(), s.y(), h + r - 1e-5), r, out);
    ASSERT_EQ(n, 1) << s.transpose();
    EXPECT_EQ(out[0].normal, Vec3(0, 0, 1));
    EXPECT_NEAR(out[0].overlap_m, 1e-5, 1e-15);
    EXPECT_EQ(out[0].hertz_radius_m, r);
    // One smooth face, one id: sliding across it keeps the tangential history.
    if (face_id == 0) face_id = out[0].feature;
    EXPECT_EQ(out[0].feature, face_id);
    // The bottom face likewise, from below.
    ASSERT_EQ(mesh_contacts(g, Vec3(s.x(), s.y(), -h - r + 1e-5), r, out), 1);
    EXPECT_EQ(out[0].normal, Vec3(0, 0, -1));
  }
}

// Sliding across the middle of a hole's rim at a fixed height, the contact moves from the face
// onto the edge: the overlap changes by no more than the step (the distance to a set is
// 1-Lipschitz; margin 1e-15 m for rounding) and the normal turns smoothly (by at most
// step / distance to the edge, the edge point's angular rate, plus 1e-12).
TEST(PlateMesh, OverlapIsContinuousAcrossTheRim) {
  const MeshGeometry g = paper_plate();
  const double a = 0.5 * g.aperture_m, h = 0.5 * g.wire_m, r = 3.5e-3, z = h + r - 1e-5;
  const double step = 1e-7;
  MeshContact out[kMaxMeshContacts];
  double last_overlap = -1;
  Vec3 last_normal(0, 0, 1);
  int face = 0, edge = 0;
  for (double u = a + 1e-3; u > a - 1e-3; u -= step) {
    const int n = mesh_contacts(g, Vec3(u, 0, z), r, out);
    ASSERT_LE(n, 1);
    const double overlap = n ? out[0].overlap_m : 0.0;
    if (n) (out[0].normal == Vec3(0, 0, 1) ? face : edge)++;
    if (last_overlap >= 0) {
      ASSERT_LE(std::abs(overlap - last_overlap), step + 1e-15) << "u - a = " << u - a;
      if (n) {
        ASSERT_LE((out[0].normal - last_normal).norm(), step / (z - h) + 1e-12);
      }
    }
    last_overlap = overlap;
    if (n) last_normal = out[0].normal;
  }
  EXPECT_GT(face, 0);
  EXPECT_GT(edge, 0);
  EXPECT_EQ(last_overlap, 0.0);  // 1 mm into the hole the sphere has left the rim
}

// Near a hole's corner two rim contacts merge into one patch. Along lines that cross the corner
// region (from the hole onto either bar, and past the corner at 7 um and at 50 um) the Hertz
// load must not jump: per 1e-7 m step it changes by less than 1% of its size. The
// step-to-step change of a smooth load here is ~ step / (patch size ~ 0.4 mm), measured at most
// 0.2%; a double count at the rim jumps by half the load (measured 49-50% with the corner
// sharing switched off).
TEST(PlateMesh, LoadIsContinuousAroundAHoleCorner) {
  const MeshGeometry g = paper_plate();
  const double a = 0.5 * g.aperture_m, h = 0.5 * g.wire_m, r = 3.5e-3, z = h + r - 2e-5;
  struct Line {
    Vec3 from, dir;
  };
  const std::vector<Line> lines = {
      {{a - 3e-4, a - 2e-5, z}, {1, 0, 0}},           // onto the +x bar close to the corner
      {{a - 2e-5, a - 3e-4, z}, {0, 1, 0}},           // onto the +y bar
      {{a - 3e-4, a - 3e-4 + 1e-5, z}, {1, 1, 0}},    // diagonal, 7 um past the corner
      {{a - 3e-4, a - 1e-4, z}, {1, 0.3, 0}},         // oblique
      {{a - 3e-4, a - 3e-4 - 7e-5, z}, {1, 1, 0}},    // diagonal, 50 um past the corner
  };
  const double step = 1e-7;
  MeshContact out[kMaxMeshContacts];
  for (const Line& line : lines) {
    const Vec3 dir = line.dir.normalized();
    Vec3 last = hertz_load(out, mesh_contacts(g, line.from, r, out));
    double worst = 0;
    for (int s = 1; s <= 6000; ++s) {
      const Vec3 load = hertz_load(out, mesh_contacts(g, line.from + s * step * dir, r, out));
      const double scale = std::max(load.norm(), last.norm());
      if (scale > 0) worst = std::max(worst, (load - last).norm() / scale);
      last = load;
    }
    EXPECT_LT(worst, 0.01) << "line from " << line.from.transpose();
  }
}

// A sphere in a hole's corner, within the plate's thickness, touching both wall faces: two
// separate patches (a room's corner), each a full contact (R* = r), normals -x and -y.
// Tolerance 1e-12 (unit vectors of mm-scale differences).
TEST(PlateMesh, TwoWallsOfACornerAreTwoContacts) {
  const MeshGeometry g = paper_plate();
  const double a = 0.5 * g.aperture_m, r = 3.5e-3;
  const Vec3 c(a - r + 1e-5, a - r + 1e-5, 0.0);
  MeshContact out[kMaxMeshContacts];
  ASSERT_EQ(mesh_contacts(g, c, r, out), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NEAR(out[k].overlap_m, 1e-5, 1e-15);
    EXPECT_EQ(out[k].hertz_radius_m, r);
    EXPECT_NEAR(std::abs(out[k].normal.x()) + std::abs(out[k].normal.y()), 1.0, 1e-12);
    EXPECT_LT(out[k].normal.x() + out[k].normal.y(), 0.0);
  }
  EXPECT_NE(out[0].feature, out[1].feature);
}

// A sphere seated in a hole rests on its four rim edges: four full contacts with distinct,
// stable feature ids (the same wall keeps its id when the sphere shifts a little).
TEST(PlateMesh, SeatedSphereTouchesFourDistinctWalls) {
  const MeshGeometry g = paper_plate();
  const double a = 0.5 * g.aperture_m, h = 0.5 * g.wire_m, r = 5.0e-3;
  const double z = h + std::sqrt(r * r - a * a) - 1e-5;
  MeshContact out[kMaxMeshContacts], moved[kMaxMeshContacts];
  const Vec3 c(2 * g.pitch_m, -g.pitch_m, z);
  ASSERT_EQ(mesh_contacts(g, c, r, out), 4);
  ASSERT_EQ(mesh_contacts(g, c + Vec3(2e-6, -3e-6, 0), r, moved), 4);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(out[k].hertz_radius_m, r);
    EXPECT_EQ(out[k].feature, moved[k].feature);
    for (int l = 0; l < k; ++l) EXPECT_NE(out[k].feature, out[l].feature);
  }
}

}  // namespace
}  // namespace sievelab
