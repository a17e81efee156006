// The sieve as an analytic lattice (paper Fig. 4): woven wires (Eqs. 15-16), a plate with
// square holes, chains of beads, a flat floor, or nothing. All queries are in the MESH FRAME:
// the mesh's own coordinates, z measured from its mid-plane at rest (the caller subtracts the
// vibration displacement). A particle looks up only the features of its own and neighbouring
// apertures, in constant time.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/model/scene.hpp"

namespace sievelab {

using Vec3 = Eigen::Vector3d;

// One sphere-mesh contact.
struct MeshContact {
  std::uint64_t feature = 0;  // stable id of the wire / bar face / edge / bead (contact history key)
  Vec3 normal{0, 0, 1};       // unit, from the mesh surface towards the sphere centre
  double overlap_m = 0;       // > 0 when reported
  Vec3 point_m{0, 0, 0};      // contact point on the mesh surface, mesh frame
  double hertz_radius_m = 0;  // effective radius R* of the Hertz law for this contact (see mesh docs)
};

// At most this many mesh contacts per sphere (a sphere in a plate hole touches 4 edges;
// one on a bead cell up to 8 beads).
inline constexpr int kMaxMeshContacts = 12;

// Geometry derived from the scene, plain numbers.
struct MeshGeometry {
  MeshKind kind = MeshKind::none;
  double aperture_m = 0;       // clear opening w
  double wire_m = 0;           // wire gauge d_m (woven) / bar width = thickness (plate)
  double bead_diameter_m = 0;  // bead mesh
  double pitch_m = 0;          // lattice period (aperture centre to aperture centre)
  double top_z_m = 0;          // highest point of the mesh surface (mesh frame)
  double bottom_z_m = 0;       // lowest point of the mesh (mesh frame); below it a particle is sieved
  double column_radius_m = 0;  // apertures wholly inside this circle are countable
  // Woven only (Eqs. 15-16): centre line z = p sin(q kappa), p = d_m/2, q = pi/pitch.
  double wave_amplitude_m = 0;
  double wave_number_prad = 0;
  // Bead only: beads per lattice side and their spacing along a chain.
  int beads_per_side = 0;
  double bead_spacing_m = 0;
};

MeshGeometry make_mesh_geometry(const MeshSection& mesh, double column_radius_m);

// All contacts of a sphere (centre c, radius r, in the mesh frame) with the mesh.
// Writes up to kMaxMeshContacts entries into out and returns how many.
int mesh_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContact* out);

// Diameter of the largest sphere that passes an aperture through its centre
// (w for woven and plate; computed from the bead layout for bead; 0 for floor; inf for none).
double largest_passing_diameter_m(const MeshGeometry& g);

// The aperture lattice: aperture (i, j) has its centre at (i * pitch, j * pitch); (0, 0) on the axis.
struct ApertureIndex {
  int i = 0, j = 0;
};
ApertureIndex aperture_of(const MeshGeometry& g, double x_m, double y_m);  // the cell holding (x, y)

// Apertures wholly inside the column's circle, in a fixed order (row-major by j then i).
std::vector<ApertureIndex> countable_apertures(const MeshGeometry& g);

// Height of the mesh's top surface over aperture cell (i, j) used by the blocking test
// (DESIGN.md: a blocking particle's lowest point lies below it).
double aperture_top_z_m(const MeshGeometry& g, ApertureIndex a);

// Woven-mesh centre line of wire `index` running along `axis` (0 = x, 1 = y), at coordinate
// kappa along the wire: height z (Eqs. 15-16, neighbouring wires in antiphase).
double woven_centre_z_m(const MeshGeometry& g, int axis, int index, double kappa_m);

}  // namespace sievelab
