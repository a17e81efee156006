// Mesh geometry shared by all kinds (core/mesh/mesh.cpp): lattice, countable apertures, the
// largest passing sphere, and the geometric sieve checks of DESIGN.md — a sphere below the
// passing size falls through every mesh kind, one above it is caught symmetrically.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <utility>

#include "core/mesh/mesh.hpp"

namespace sievelab {
namespace {

MeshGeometry geometry(MeshKind kind) {
  MeshSection m;
  m.kind = kind;
  if (kind == MeshKind::bead) m.aperture_m = 9.6e-3;  // the paper's bead aperture (Shimosaka)
  return make_mesh_geometry(m, 0.1);
}

constexpr MeshKind kSieves[] = {MeshKind::woven, MeshKind::plate, MeshKind::bead};

// Lowers a sphere of radius r down the vertical line through (x, y), from well above the mesh
// to well below it, in steps of 1 um; returns the number of heights at which it touches.
// 1 um resolves any contact band of the tests below: a sphere 1e-4 m over the passing size
// overlaps over a band of heights at least ~0.5 mm high.
int touching_heights(const MeshGeometry& g, double x, double y, double r) {
  MeshContact out[kMaxMeshContacts];
  int touching = 0;
  for (double z = g.top_z_m + r + 1e-3; z > g.bottom_z_m - r - 1e-3; z -= 1e-6)
    if (mesh_contacts(g, Vec3(x, y, z), r, out) > 0) ++touching;
  return touching;
}

TEST(MeshGeometry, DerivedNumbersFollowTheScene) {
  const MeshGeometry woven = geometry(MeshKind::woven);
  EXPECT_DOUBLE_EQ(woven.pitch_m, 8.5e-3 + 2.125e-3);
  EXPECT_DOUBLE_EQ(woven.wave_amplitude_m, 0.5 * 2.125e-3);
  EXPECT_DOUBLE_EQ(woven.wave_number_prad, std::numbers::pi / woven.pitch_m);
  const MeshGeometry plate = geometry(MeshKind::plate);
  EXPECT_DOUBLE_EQ(plate.top_z_m, 0.5 * 2.125e-3);
  EXPECT_DOUBLE_EQ(plate.bottom_z_m, -0.5 * 2.125e-3);
  const MeshGeometry bead = geometry(MeshKind::bead);
  EXPECT_DOUBLE_EQ(bead.pitch_m, 9.6e-3 + 4.25e-3);
  EXPECT_EQ(bead.beads_per_side, 3);  // 13.85 mm / 4.25 mm = 3.26 beads fit per pitch
  EXPECT_GE(bead.bead_spacing_m, bead.bead_diameter_m);  // beads never overlap
  const MeshGeometry floor = geometry(MeshKind::floor);
  EXPECT_EQ(floor.top_z_m, 0.0);
  EXPECT_LT(floor.bottom_z_m, 0.0);
  const MeshGeometry none = geometry(MeshKind::none);
  EXPECT_TRUE(std::isinf(none.bottom_z_m) && none.bottom_z_m < 0);
  EXPECT_TRUE(std::isinf(largest_passing_diameter_m(none)));
  EXPECT_EQ(largest_passing_diameter_m(floor), 0.0);
}

TEST(MeshGeometry, ApertureOfMapsEachCellToItsCentre) {
  const MeshGeometry g = geometry(MeshKind::woven);
  const double P = g.pitch_m;
  for (int j = -9; j <= 9; ++j) {
    for (int i = -9; i <= 9; ++i) {
      for (double fx : {-0.499, 0.0, 0.499}) {
        for (double fy : {-0.499, 0.3}) {
          const ApertureIndex a = aperture_of(g, (i + fx) * P, (j + fy) * P);
          EXPECT_EQ(a.i, i);
          EXPECT_EQ(a.j, j);
        }
      }
    }
  }
}

// Every listed aperture's clear opening (its four corners, the square being convex) lies inside
// the column circle, every omitted one near it pokes out, and the order is row-major (j, then i).
TEST(MeshGeometry, CountableAperturesAreExactlyThoseWhollyInside) {
  for (MeshKind kind : kSieves) {
    const MeshGeometry g = geometry(kind);
    const double R = g.column_radius_m, h = 0.5 * g.aperture_m;
    const auto inside = [&](int i, int j) {
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0})
          if (std::hypot(i * g.pitch_m + sx * h, j * g.pitch_m + sy * h) > R) return false;
      return true;
    };
    const std::vector<ApertureIndex> list = countable_apertures(g);
    ASSERT_FALSE(list.empty());
    std::set<std::pair<int, int>> listed;
    for (std::size_t n = 0; n < list.size(); ++n) {
      EXPECT_TRUE(inside(list[n].i, list[n].j)) << list[n].i << "," << list[n].j;
      listed.insert({list[n].i, list[n].j});
      if (n > 0) {
        const bool ordered = list[n - 1].j < list[n].j ||
                             (list[n - 1].j == list[n].j && list[n - 1].i < list[n].i);
        EXPECT_TRUE(ordered) << "row-major order broken at " << n;
      }
    }
    EXPECT_EQ(listed.size(), list.size()) << "duplicates";
    const int n = static_cast<int>(R / g.pitch_m) + 3;
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i)
        if (!listed.count({i, j})) {
          EXPECT_FALSE(inside(i, j)) << "omitted " << i << "," << j;
        }
  }
  // The woven mesh of the paper in a 0.2 m column: about pi R^2 / P^2 = 278 cells, fewer whole.
  const std::size_t woven = countable_apertures(geometry(MeshKind::woven)).size();
  EXPECT_GT(woven, 200u);
  EXPECT_LT(woven, 279u);
}

// A sphere through an aperture centre: the largest passing diameter minus 1e-6 m never touches
// at any height; 1e-4 m larger it does (the brief's two bounds). Checked at the axis aperture
// and at an off-axis one (3, -2), which for the woven mesh is the mirror image in z.
TEST(MeshGeometry, LargestPassingDiameterIsSharp) {
  for (MeshKind kind : kSieves) {
    const MeshGeometry g = geometry(kind);
    const double D = largest_passing_diameter_m(g);
    for (const ApertureIndex a : {ApertureIndex{0, 0}, ApertureIndex{3, -2}}) {
      const double x = a.i * g.pitch_m, y = a.j * g.pitch_m;
      EXPECT_EQ(touching_heights(g, x, y, 0.5 * (D - 1e-6)), 0) << to_string(kind);
      EXPECT_GT(touching_heights(g, x, y, 0.5 * (D + 1e-4)), 0) << to_string(kind);
    }
  }
  EXPECT_DOUBLE_EQ(largest_passing_diameter_m(geometry(MeshKind::woven)), 8.5e-3);
  EXPECT_DOUBLE_EQ(largest_passing_diameter_m(geometry(MeshKind::plate)), 8.5e-3);
}

// The paper's small particles (0.7 w and 0.9 w) fall through a woven or plate aperture without
// touching it, dropped over its centre.
TEST(MeshGeometry, SmallSpheresFallThroughTheApertureCentre) {
  for (MeshKind kind : kSieves) {
    const MeshGeometry g = geometry(kind);
    for (double f : {0.7, 0.9, 0.999})
      EXPECT_EQ(touching_heights(g, 0, 0, 0.5 * f * largest_passing_diameter_m(g)), 0)
          << to_string(kind) << " " << f;
  }
}

// A sphere of 1.2 w lowered over the aperture centre until it first touches, then 1e-5 m more:
// every contact pushes it up (normal z > 0), the contacts are alike (equal overlaps, the mesh
// being symmetric about the aperture's axis under a quarter turn) and the horizontal push
// cancels. Tolerances: 1e-12 m on overlaps, 1e-12 on unit-vector sums (rounding of mm-scale
// geometry, ~1e-18 m, amplified by the closest-point iteration at most to ~1e-14).
TEST(MeshGeometry, OversizeSphereRestsSymmetricallyOnEveryMesh) {
  for (MeshKind kind : kSieves) {
    const MeshGeometry g = geometry(kind);
    const double r = 0.6 * g.aperture_m;
    MeshContact out[kMaxMeshContacts];
    double z = g.top_z_m + r + 1e-3;
    while (mesh_contacts(g, Vec3(0, 0, z), r, out) == 0) z -= 1e-7;
    const int n = mesh_contacts(g, Vec3(0, 0, z - 1e-5), r, out);
    ASSERT_GE(n, 4) << to_string(kind);
    Vec3 sum(0, 0, 0);
    for (int k = 0; k < n; ++k) {
      EXPECT_GT(out[k].normal.z(), 0.0) << to_string(kind);
      EXPECT_NEAR(out[k].overlap_m, out[0].overlap_m, 1e-12) << to_string(kind);
      EXPECT_NEAR(out[k].normal.norm(), 1.0, 1e-12);
      sum += out[k].normal;
    }
    EXPECT_NEAR(sum.x(), 0.0, 1e-12) << to_string(kind);
    EXPECT_NEAR(sum.y(), 0.0, 1e-12) << to_string(kind);
    EXPECT_GT(sum.z(), 0.0);
    // Lowered 1e-5 m past a first touch found to 1e-7 m, the overlap cannot exceed 1e-5 + 1e-7 m
    // (the distance to the mesh changes no faster than the centre moves).
    EXPECT_GT(out[0].overlap_m, 0.0);
    EXPECT_LE(out[0].overlap_m, 1e-5 + 1e-7) << to_string(kind);
  }
}

TEST(MeshGeometry, FloorPushesUpEverywhereAndNoneNever) {
  const MeshGeometry floor = geometry(MeshKind::floor);
  MeshContact out[kMaxMeshContacts];
  ASSERT_EQ(mesh_contacts(floor, Vec3(0.03, -0.07, 0.004), 0.005, out), 1);
  EXPECT_DOUBLE_EQ(out[0].overlap_m, 0.001);
  EXPECT_EQ(out[0].normal, Vec3(0, 0, 1));
  EXPECT_DOUBLE_EQ(out[0].hertz_radius_m, 0.005);
  EXPECT_EQ(mesh_contacts(floor, Vec3(0, 0, 0.0051), 0.005, out), 0);
  EXPECT_TRUE(countable_apertures(floor).empty());
  const MeshGeometry none = geometry(MeshKind::none);
  EXPECT_EQ(mesh_contacts(none, Vec3(0, 0, 0), 0.005, out), 0);
  EXPECT_TRUE(countable_apertures(none).empty());
}

// A centre that is NaN or absurdly far (a blown-up particle, caught by the stability guard)
// gets no contact and no out-of-range lattice index, from every kind.
TEST(MeshGeometry, WildCentresHaveNoContacts) {
  MeshContact out[kMaxMeshContacts];
  for (MeshKind kind : kSieves) {
    const MeshGeometry g = geometry(kind);
    EXPECT_EQ(mesh_contacts(g, Vec3(std::nan(""), 0, 0), 0.005, out), 0);
    EXPECT_EQ(mesh_contacts(g, Vec3(0, 1e300, 0), 0.005, out), 0);
    const ApertureIndex a = aperture_of(g, std::nan(""), -1e300);
    EXPECT_EQ(a.i, 0);
    EXPECT_LE(a.j, 0);
  }
}

}  // namespace
}  // namespace sievelab
