// Bead mesh layout (paper Fig. 4b, after Shimosaka et al.): chains of spheres of diameter
// bead_diameter_m lying in the mesh mid-plane (z = 0) along the lattice lines.
//
// Layout (our choice; the paper gives only the bead size 4.25 mm and the 9.6 mm aperture):
//  - mesh.bead_aperture = "between_chains" (default): the clear opening between two parallel
//    chains is aperture_m, so pitch = aperture_m + bead_d; "passing": aperture_m is the largest
//    sphere that passes an aperture centre (bead_passing_diameter_m) and the pitch is solved for
//    it (9.6 mm: pitch 13.14 mm, 8.89 mm between chains);
//  - chains along x sit at y = (j + 1/2) pitch, chains along y at x = (i + 1/2) pitch;
//  - a node bead sits at every lattice crossing ((i + 1/2) pitch, (j + 1/2) pitch); along each
//    side between two nodes the beads are evenly spaced, bead k of a chain at
//    kappa_k = pitch / 2 + k * bead_spacing_m (nodes at k = 0 mod beads_per_side);
//  - beads_per_side m = floor(pitch / bead_d), so bead_spacing_m = pitch / m >= bead_d: beads
//    never overlap and sit as close to touching as the pitch allows. For the paper's numbers
//    (pitch 13.85 mm, bead 4.25 mm) m = 3, spacing 4.617 mm, a 0.367 mm gap between beads (no
//    particle of the bed can use it).
//  - a node belongs to the x-chain (axis 0); the y-chains skip k = 0 mod m so each bead exists
//    exactly once.
// With m odd no bead sits at the middle of a side, so a sphere through the aperture centre
// passes up to 2 sqrt(pitch^2/4 + e^2) - bead_d, e the distance from the side's middle to its
// nearest bead (e = pitch/6 for m = 3: 10.35 mm for the paper's bead mesh, vs the 9.6 mm clear
// opening between chains); see bead_passing_diameter_m.
#pragma once
#include "core/mesh/mesh.hpp"

namespace sievelab {

// Chain coordinate of bead k (along the chain's own axis).
inline double bead_chain_coordinate_m(const MeshGeometry& g, int k) {
  return 0.5 * g.pitch_m + k * g.bead_spacing_m;
}

// True for the node beads (lattice crossings), which belong to the x-chains only.
inline bool bead_is_node(const MeshGeometry& g, int k) { return k % g.beads_per_side == 0; }

// Centre of bead k of chain `chain` running along `axis` (0 = x, 1 = y), mesh frame.
inline Vec3 bead_centre_m(const MeshGeometry& g, int axis, int chain, int k) {
  const double across = (chain + 0.5) * g.pitch_m;
  const double along = bead_chain_coordinate_m(g, k);
  return axis == 0 ? Vec3(along, across, 0.0) : Vec3(across, along, 0.0);
}

// Largest sphere through an aperture centre (see the layout note above).
double bead_passing_diameter_m(const MeshGeometry& g);

}  // namespace sievelab
