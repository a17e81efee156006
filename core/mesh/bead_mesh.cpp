// Bead mesh contacts: sphere-sphere with the beads near the sphere (layout in bead_mesh.hpp).
// Only the chains whose band |across - c| < r + bead_d/2 the sphere reaches, and along them only
// the beads within the same reach, are visited: constant time per sphere.
// Hertz radius: two spheres, R* = r rb / (r + rb) (Hertz 1882; Johnson 1985, Sec. 4.2).
#include <cmath>

#include "core/mesh/bead_mesh.hpp"
#include "core/mesh/mesh_features.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void bead_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list) {
  const double rb = 0.5 * g.bead_diameter_m;
  const double reach = r + rb;
  if (std::abs(c.z()) >= reach) return;  // bead centres lie in z = 0
  const double reach2 = reach * reach;
  const double hertz = r * rb / (r + rb);
  const double P = g.pitch_m, s = g.bead_spacing_m;
  for (int axis = 0; axis < 2; ++axis) {
    const double c_across = axis == 0 ? c.y() : c.x();
    const double c_along = axis == 0 ? c.x() : c.y();
    const int first_chain = static_cast<int>(std::ceil((c_across - reach) / P - 0.5));
    const int last_chain = static_cast<int>(std::floor((c_across + reach) / P - 0.5));
    const int first_bead = static_cast<int>(std::ceil((c_along - reach - 0.5 * P) / s));
    const int last_bead = static_cast<int>(std::floor((c_along + reach - 0.5 * P) / s));
    for (int chain = first_chain; chain <= last_chain; ++chain) {
      for (int k = first_bead; k <= last_bead; ++k) {
        if (axis == 1 && bead_is_node(g, k)) continue;  // nodes belong to the x-chains
        const Vec3 b = bead_centre_m(g, axis, chain, k);
        const Vec3 d = c - b;
        const double dist2 = d.squaredNorm();
        if (dist2 >= reach2) continue;
        const double dist = std::sqrt(dist2);
        MeshContact m;
        m.feature = mesh_feature_id(MeshFeatureType::bead, axis, chain, k);
        m.normal = dist > 0 ? Vec3(d / dist) : Vec3(0, 0, 1);
        m.overlap_m = reach - dist;
        m.point_m = b + rb * m.normal;
        m.hertz_radius_m = hertz;
        list.add(m);
      }
    }
  }
}

}  // namespace sievelab
