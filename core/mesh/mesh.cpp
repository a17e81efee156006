// Mesh geometry from the scene and the aperture lattice shared by every mesh kind.
//
// Lattice (DESIGN.md): aperture (i, j) is centred at (i * pitch, j * pitch), aperture (0, 0)
// on the column axis; the wires / bars / bead chains run along the cell borders
// x = (i + 1/2) pitch and y = (j + 1/2) pitch. z is measured from the mesh mid-plane at rest.
//   woven: pitch = w + d_m, centre lines z = +-(d_m/2) sin(pi kappa / pitch), so the surface
//          spans [-d_m, d_m] (top = p + d_m/2 with p = d_m/2), see woven_mesh.cpp;
//   plate: pitch = w + d_m, bars of width = thickness = d_m, surface spans [-d_m/2, d_m/2];
//   bead:  pitch = w + bead_d, bead centres in z = 0, surface spans [-bead_d/2, bead_d/2];
//   floor: the plane z = 0 is the top; nothing passes, bottom_z = -d_m (a thin floor: only a
//          particle that tunnels through it would be counted as sieved);
//   none:  no surface; top_z = bottom_z = -infinity, so nothing is ever sieved or blocked.
#include "core/mesh/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/mesh/bead_mesh.hpp"
#include "core/mesh/mesh_features.hpp"

namespace sievelab {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// The bead layout at a pitch: as many beads per side as fit without overlap (the 1e-9 lets an
// exact fit count), evenly spaced (bead_mesh.hpp).
void set_bead_pitch(MeshGeometry& g, double pitch_m) {
  g.pitch_m = pitch_m;
  g.beads_per_side = std::max(1, static_cast<int>(std::floor(pitch_m / g.bead_diameter_m * (1.0 + 1e-9))));
  g.bead_spacing_m = pitch_m / g.beads_per_side;
}

// The pitch whose passing size (bead_passing_diameter_m) is passing_m, by bisection. The passing
// size lies between pitch - bead_d (e = 0) and sqrt(2) pitch - bead_d (e = pitch/2), which
// brackets the pitch; it grows with the pitch at a fixed number of beads per side.
void set_bead_pitch_for_passing(MeshGeometry& g, double passing_m) {
  double lo = (passing_m + g.bead_diameter_m) / std::numbers::sqrt2, hi = passing_m + g.bead_diameter_m;
  for (int iteration = 0; iteration < 100 && hi - lo > 1e-15; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    set_bead_pitch(g, mid);
    (bead_passing_diameter_m(g) < passing_m ? lo : hi) = mid;
  }
  set_bead_pitch(g, hi);
}
}  // namespace

MeshGeometry make_mesh_geometry(const MeshSection& mesh, double column_radius_m) {
  MeshGeometry g;
  g.kind = mesh.kind;
  g.column_radius_m = column_radius_m;
  switch (mesh.kind) {
    case MeshKind::woven: {
      g.aperture_m = mesh.aperture_m;
      g.wire_m = mesh.wire_m;
      g.pitch_m = mesh.aperture_m + mesh.wire_m;
      // Touching at every crossing: the two centre lines are 2p = d_m apart there.
      g.wave_amplitude_m = 0.5 * mesh.wire_m;
      g.wave_number_prad = std::numbers::pi / g.pitch_m;
      g.top_z_m = g.wave_amplitude_m + 0.5 * mesh.wire_m;
      g.bottom_z_m = -g.top_z_m;
      break;
    }
    case MeshKind::plate:
      g.aperture_m = mesh.aperture_m;
      g.wire_m = mesh.wire_m;
      g.pitch_m = mesh.aperture_m + mesh.wire_m;
      g.top_z_m = 0.5 * mesh.wire_m;
      g.bottom_z_m = -g.top_z_m;
      break;
    case MeshKind::bead: {
      g.bead_diameter_m = mesh.bead_diameter_m;
      g.aperture_m = mesh.aperture_m;  // the clear opening between chains
      if (mesh.bead_aperture == BeadAperture::passing) {
        set_bead_pitch_for_passing(g, mesh.aperture_m);
        g.aperture_m = g.pitch_m - g.bead_diameter_m;
      } else {
        set_bead_pitch(g, mesh.aperture_m + mesh.bead_diameter_m);
      }
      g.top_z_m = 0.5 * mesh.bead_diameter_m;
      g.bottom_z_m = -g.top_z_m;
      break;
    }
    case MeshKind::floor:
      g.wire_m = mesh.wire_m;
      g.top_z_m = 0.0;
      g.bottom_z_m = -mesh.wire_m;
      break;
    case MeshKind::none:
      g.top_z_m = -kInf;
      g.bottom_z_m = -kInf;
      break;
  }
  return g;
}

double largest_passing_diameter_m(const MeshGeometry& g) {
  switch (g.kind) {
    case MeshKind::woven:
      // Along the aperture's axis the nearest wire surface is the wire at mid-side, whose
      // centre line crosses z = 0 there at a horizontal distance pitch/2 from the axis; every
      // other point of a wire is farther, so the opening is pitch - d_m = w.
      return g.aperture_m;
    case MeshKind::plate: return g.aperture_m;  // the square hole's inscribed circle
    case MeshKind::bead: return bead_passing_diameter_m(g);
    case MeshKind::floor: return 0.0;
    case MeshKind::none: return kInf;
  }
  return 0.0;
}

ApertureIndex aperture_of(const MeshGeometry& g, double x_m, double y_m) {
  if (!(g.pitch_m > 0)) return {};
  // Clamped so that a wild coordinate (or NaN, mapped to 0) cannot overflow the int cast.
  const auto index = [&](double v) {
    const double n = std::floor(v / g.pitch_m + 0.5);
    return n == n ? static_cast<int>(std::clamp(n, -1e9, 1e9)) : 0;
  };
  return {index(x_m), index(y_m)};
}

std::vector<ApertureIndex> countable_apertures(const MeshGeometry& g) {
  std::vector<ApertureIndex> out;
  if (!(g.pitch_m > 0) || !(g.column_radius_m > 0)) return out;
  // The clear opening of aperture (i, j) is the square of side w about its centre; it lies
  // wholly inside the circle when its corner farthest from the axis does.
  const double half = 0.5 * g.aperture_m;
  const double r2 = g.column_radius_m * g.column_radius_m;
  const int n = static_cast<int>(std::ceil(g.column_radius_m / g.pitch_m)) + 1;
  for (int j = -n; j <= n; ++j) {
    for (int i = -n; i <= n; ++i) {
      const double fx = std::abs(i) * g.pitch_m + half;
      const double fy = std::abs(j) * g.pitch_m + half;
      if (fx * fx + fy * fy <= r2) out.push_back({i, j});
    }
  }
  return out;
}

double aperture_top_z_m(const MeshGeometry& g, ApertureIndex /*a*/) {
  // Every aperture of a lattice is alike, so the rim height does not depend on (i, j).
  switch (g.kind) {
    case MeshKind::woven:
      // The rim of a woven aperture climbs from the under-wire's top (0) to the over-wire's top
      // (d_m) along each side; its mean, met at mid-side where the centre line crosses z = 0,
      // is d_m/2. A particle sitting in the aperture reaches below it, one resting on a
      // crossing (lowest point ~ d_m) does not.
      return g.wave_amplitude_m;
    case MeshKind::plate:
    case MeshKind::bead:
    case MeshKind::floor: return g.top_z_m;
    case MeshKind::none: return -kInf;
  }
  return g.top_z_m;
}

double bead_passing_diameter_m(const MeshGeometry& g) {
  // Side beads of the chain y = pitch/2 lie at x = pitch/2 - k * spacing, k = 0..m; the bead
  // nearest the side's middle is the closest to the aperture axis, at horizontal distance
  // sqrt(pitch^2/4 + e^2). A vertical line at that distance misses a sphere of radius
  // bead_d/2 by exactly the passing radius.
  double e = kInf;
  for (int k = 0; k <= g.beads_per_side; ++k)
    e = std::min(e, std::abs(0.5 * g.pitch_m - k * g.bead_spacing_m));
  return 2.0 * std::sqrt(0.25 * g.pitch_m * g.pitch_m + e * e) - g.bead_diameter_m;
}

double woven_centre_z_m(const MeshGeometry& g, int axis, int index, double kappa_m) {
  // Eqs. 15-16 with the origin at an aperture centre: x-wire j: z = p (-1)^j sin(q x),
  // y-wire i: z = -p (-1)^i sin(q y). See woven_mesh.cpp for why both are sines here.
  const double parity = (index & 1) ? -1.0 : 1.0;
  const double sign = axis == 0 ? parity : -parity;
  return sign * g.wave_amplitude_m * std::sin(g.wave_number_prad * kappa_m);
}

int mesh_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContact* out) {
  MeshContactList list(out);
  // A centre that is not a number or beyond any column (the stability guard's business) has no
  // mesh contacts; this also keeps the kernels' lattice index casts in range.
  constexpr double kFar_m = 1e6;
  if (!(std::abs(c.x()) < kFar_m && std::abs(c.y()) < kFar_m && std::abs(c.z()) < kFar_m && r > 0))
    return 0;
  switch (g.kind) {
    case MeshKind::woven: woven_contacts(g, c, r, list); break;
    case MeshKind::plate: plate_contacts(g, c, r, list); break;
    case MeshKind::bead: bead_contacts(g, c, r, list); break;
    case MeshKind::floor:
      // The floor's top is z = 0; the normal is +z wherever the centre is (a plane, R* = r).
      if (c.z() < r) {
        MeshContact k;
        k.feature = mesh_feature_id(MeshFeatureType::floor, 0, 0, 0);
        k.normal = Vec3(0, 0, 1);
        k.overlap_m = r - c.z();
        k.point_m = Vec3(c.x(), c.y(), 0.0);
        k.hertz_radius_m = r;
        list.add(k);
      }
      break;
    case MeshKind::none: break;
  }
  return list.count();
}

}  // namespace sievelab
