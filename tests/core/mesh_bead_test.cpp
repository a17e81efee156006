// Bead mesh (core/mesh/bead_mesh.hpp, bead_mesh.cpp): the layout is a sieve (beads never
// overlap, chains leave no gap a bed particle can use), every bead exists once, contacts are
// sphere-sphere, and the passing diameter matches the layout's geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/mesh/bead_mesh.hpp"
#include "core/mesh/mesh.hpp"

namespace sievelab {
namespace {

MeshGeometry paper_bead() {
  MeshSection m;
  m.kind = MeshKind::bead;
  m.aperture_m = 9.6e-3;  // Shimosaka et al., as cited by the paper; beads 4.25 mm
  return make_mesh_geometry(m, 0.1);
}

std::vector<Vec3> beads_near_origin(const MeshGeometry& g) {
  std::vector<Vec3> out;
  const int m = g.beads_per_side;
  for (int axis = 0; axis < 2; ++axis)
    for (int chain = -3; chain <= 2; ++chain)
      for (int k = -3 * m; k < 3 * m; ++k)
        if (axis == 0 || !bead_is_node(g, k)) out.push_back(bead_centre_m(g, axis, chain, k));
  return out;
}

// No two beads overlap (centre distance >= bead diameter, 1e-12 m for rounding), and the gap
// between neighbours along a chain is below 1 mm — a seventh of the smallest bed particle
// (0.7 w = 6 mm of the paper), so nothing passes between beads, only through apertures.
TEST(BeadMesh, BeadsNeverOverlapAndChainsAreClosed) {
  const MeshGeometry g = paper_bead();
  const std::vector<Vec3> beads = beads_near_origin(g);
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < beads.size(); ++a)
    for (std::size_t b = 0; b < a; ++b) closest = std::min(closest, (beads[a] - beads[b]).norm());
  EXPECT_GE(closest, g.bead_diameter_m - 1e-12);
  EXPECT_LT(g.bead_spacing_m - g.bead_diameter_m, 1e-3);
  EXPECT_NEAR(closest, g.bead_spacing_m, 1e-12);  // the nearest neighbours are chain neighbours
}

// A sphere over a node bead touches that one bead once (nodes belong to one chain only): the
// overlap and normal of two spheres, and R* = r rb / (r + rb). Tolerance 1e-15 m.
TEST(BeadMesh, ANodeBeadIsOneContact) {
  const MeshGeometry g = paper_bead();
  const double r = 1e-3, rb = 0.5 * g.bead_diameter_m;
  const Vec3 node = bead_centre_m(g, 0, 1, 2 * g.beads_per_side);
  MeshContact out[kMaxMeshContacts];
  ASSERT_EQ(mesh_contacts(g, node + Vec3(0, 0, r + rb - 1e-5), r, out), 1);
  EXPECT_NEAR(out[0].overlap_m, 1e-5, 1e-15);
  EXPECT_EQ(out[0].normal, Vec3(0, 0, 1));
  EXPECT_NEAR(out[0].hertz_radius_m, r * rb / (r + rb), 1e-18);
  EXPECT_NEAR(out[0].point_m.z(), rb, 1e-15);
}

// With three beads per side the bead nearest the middle of a side sits pitch/6 off it, so a
// sphere through the aperture centre clears 2 sqrt(P^2/4 + P^2/36) - d_b = P sqrt(10)/3 - d_b
// = 10.35 mm (rather than the 9.6 mm between chains). Tolerance 1e-15 m (closed form).
TEST(BeadMesh, PassingDiameterFollowsTheLayout) {
  const MeshGeometry g = paper_bead();
  ASSERT_EQ(g.beads_per_side, 3);
  const double P = g.pitch_m;
  EXPECT_NEAR(largest_passing_diameter_m(g), P * std::sqrt(10.0) / 3.0 - g.bead_diameter_m, 1e-15);
  EXPECT_NEAR(largest_passing_diameter_m(g), 10.35e-3, 0.01e-3);
}

// mesh.bead_aperture = "passing": the 9.6 mm is the largest sphere through an aperture centre
// (solved for the pitch to 1e-12 m), still three beads per side that do not overlap; the chains
// then stand 8.89 mm apart. Brute force: a sphere 1 um smaller than the passing size dropped
// through the centre misses every bead, one 1 um larger touches one.
TEST(BeadMesh, PassingLayoutPassesExactlyTheAperture) {
  MeshSection m;
  m.kind = MeshKind::bead;
  m.aperture_m = 9.6e-3;
  m.bead_aperture = BeadAperture::passing;
  const MeshGeometry g = make_mesh_geometry(m, 0.1);
  EXPECT_NEAR(largest_passing_diameter_m(g), 9.6e-3, 1e-12);
  ASSERT_EQ(g.beads_per_side, 3);
  EXPECT_GE(g.bead_spacing_m, g.bead_diameter_m);
  EXPECT_NEAR(g.pitch_m, (9.6e-3 + 4.25e-3) * 3 / std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(g.aperture_m, g.pitch_m - g.bead_diameter_m, 1e-15);
  const auto touches = [&](double d) {
    MeshContact out[kMaxMeshContacts];
    for (double z = 0.02; z > -0.02; z -= 1e-5)
      if (mesh_contacts(g, Vec3(0, 0, z), 0.5 * d, out) > 0) return true;
    return false;
  };
  EXPECT_FALSE(touches(9.6e-3 - 1e-6));
  EXPECT_TRUE(touches(9.6e-3 + 1e-6));
  // the default layout is as before: pitch = aperture + bead
  EXPECT_EQ(paper_bead().pitch_m, 9.6e-3 + 4.25e-3);
}

// A 1.2 w sphere resting in an aperture touches the eight side beads around it, each a distinct
// feature; shifted by 2 um it touches the same eight with the same ids (the history key).
TEST(BeadMesh, OversizeSphereTouchesEightDistinctBeads) {
  const MeshGeometry g = paper_bead();
  const double r = 0.6 * g.aperture_m;
  MeshContact out[kMaxMeshContacts], moved[kMaxMeshContacts];
  double z = g.top_z_m + r;
  while (mesh_contacts(g, Vec3(g.pitch_m, 0, z), r, out) == 0) z -= 1e-7;
  const Vec3 c(g.pitch_m, 0, z - 1e-5);
  ASSERT_EQ(mesh_contacts(g, c, r, out), 8);
  ASSERT_EQ(mesh_contacts(g, c + Vec3(2e-6, 1e-6, 0), r, moved), 8);
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(out[k].feature, moved[k].feature);
    for (int l = 0; l < k; ++l) EXPECT_NE(out[k].feature, out[l].feature);
  }
}

}  // namespace
}  // namespace sievelab
