// Plate mesh: two sets of square bars (width = thickness = d_m) crossed in one plane, i.e. a
// slab |z| <= h = d_m/2 with square holes of side w centred on the aperture lattice (pitch
// w + d_m). The top face is one smooth plane, and so is the bottom.
//
// Features and their Voronoi regions (so that no contact is counted twice). Let (u, v) be the
// sphere centre relative to the centre of the hole of its own cell, a = w/2:
//  - centre over the solid (max(|u|, |v|) >= a), above the slab: the top face, one contact,
//    normal +z (below the slab: the bottom face, -z). No edge of any hole can also be a contact
//    there: its normal cone (between +z and the wall's normal, which points into the hole)
//    excludes a centre on the solid side of the wall.
//  - centre over the hole (|u|, |v| < a): each of the hole's four walls, taken as the closed
//    rectangle w x d_m, with the closest point (+-a, v, clamp(z, -h, h)): on the wall face when
//    the centre is within the slab's height, on the wall's top (bottom) edge above (below) it.
//    The edge and the face of a wall are one feature, so the history survives a sphere sliding
//    from the rim into the hole. The hole's vertical corner edges are re-entrant (seen from the
//    hole) and never a closest point; the top face's corner vertex has only +z in its normal
//    cone, where the face already claims it.
//  - centre inside the solid (only after a blow-up): one contact towards the nearest way out.
// Crossing the hole's rim the closest point moves continuously from the face to the edge, so
// the overlap is continuous. Only the own cell's hole is ever needed: it is constant time.
//
// Hole corners. Over a hole near a corner a sphere has two rim contacts, one on each wall, whose
// contact points converge on the corner; just across the rim (over the solid) it has one face
// contact with the same overlap. Counting both at full strength would double the force there.
// Where the two contact patches overlap, the pair shares one patch: each contact's Hertz radius
// is scaled by w^2 (so its elastic force by w, F ~ sqrt(R*) delta^(3/2)) with
//   w_x = 1 - g(s / c) * e_y / (e_x + e_y),   w_y = 1 - g(s / c) * e_x / (e_x + e_y),
// e_x, e_y the distances of the two contact points from the corner along their edges,
// s = sqrt(e_x^2 + e_y^2) their separation, c the larger patch chord radius sqrt(delta (2r -
// delta)), and g = 1 for s <= c, falling linearly to 0 at s = 2c. Then: at the rim next to a
// corner the far wall's weight -> 0 (continuous with the single face contact), on the
// diagonal at the corner both are 1/2 (two halves of one contact), and separate patches (a
// sphere seated in the hole, or in a corner touching both wall faces) keep full weight.
// Flat faces and straight edges: R* = r. A face is a plane; an edge of the bars is taken as
// locally flat as well, because a sharp edge's Hertz radius (0) is not physical and any other
// value would make the force jump as the contact point crosses from the face onto the edge.
#include <algorithm>
#include <cmath>

#include "core/mesh/mesh_features.hpp"
#include "core/util/cpu_clones.hpp"

namespace sievelab {

namespace {

struct WallHit {
  bool active = false;
  double distance_m = 0;
  Vec3 foot_local{0, 0, 0};  // closest point, relative to the hole centre
  double weight = 1;
};

constexpr int kSideSign[4] = {+1, -1, +1, -1};  // +x, -x, +y, -y walls

double patch_chord_m(double r, double overlap_m) {
  const double d = std::min(overlap_m, r);
  return std::sqrt(d * (2.0 * r - d));
}

void emit(MeshContactList& list, std::uint64_t feature, const Vec3& normal, double overlap_m,
          const Vec3& point_m, double hertz_radius_m) {
  MeshContact k;
  k.feature = feature;
  k.normal = normal;
  k.overlap_m = overlap_m;
  k.point_m = point_m;
  k.hertz_radius_m = hertz_radius_m;
  list.add(k);
}

}  // namespace

SIEVELAB_FLATTEN SIEVELAB_CPU_CLONES void plate_contacts(const MeshGeometry& g, const Vec3& c, double r, MeshContactList& list) {
  const double h = 0.5 * g.wire_m;
  if (std::abs(c.z()) - h >= r) return;  // outside the slab's reach
  const double a = 0.5 * g.aperture_m;
  const ApertureIndex cell = aperture_of(g, c.x(), c.y());
  const Vec3 hole(cell.i * g.pitch_m, cell.j * g.pitch_m, 0.0);
  const double u = c.x() - hole.x(), v = c.y() - hole.y(), z = c.z();

  if (std::abs(u) >= a || std::abs(v) >= a) {
    // Over the solid.
    if (z >= h || z <= -h) {
      const int face = z > 0 ? 0 : 1;
      const double sign = face == 0 ? 1.0 : -1.0;
      emit(list, mesh_feature_id(MeshFeatureType::plate_face, face, 0, 0), Vec3(0, 0, sign),
           r - (std::abs(z) - h), Vec3(c.x(), c.y(), sign * h), r);
      return;
    }
    // Inside the solid: out through the nearer face or into the own hole, whichever is closer.
    const double dx = std::max(std::abs(u) - a, 0.0), dy = std::max(std::abs(v) - a, 0.0);
    const double to_hole = std::sqrt(dx * dx + dy * dy);
    const double to_face = h - std::abs(z);
    if (to_face <= to_hole) {
      const int face = z >= 0 ? 0 : 1;
      const double sign = face == 0 ? 1.0 : -1.0;
      emit(list, mesh_feature_id(MeshFeatureType::plate_face, face, 0, 0), Vec3(0, 0, sign),
           r + to_face, Vec3(c.x(), c.y(), sign * h), r);
    } else {
      const int side = dx >= dy ? (u > 0 ? 0 : 1) : (v > 0 ? 2 : 3);
      // On the wall's plane itself (to_hole = 0) the way out is straight into the hole.
      const Vec3 n = to_hole > 0 ? Vec3(u > 0 ? -dx / to_hole : dx / to_hole,
                                        v > 0 ? -dy / to_hole : dy / to_hole, 0)
                                 : (side < 2 ? Vec3(u > 0 ? -1 : 1, 0, 0) : Vec3(0, v > 0 ? -1 : 1, 0));
      emit(list, mesh_feature_id(MeshFeatureType::plate_wall, side, cell.i, cell.j), n, r + to_hole,
           Vec3(c.x(), c.y(), z) - to_hole * n, r);
    }
    return;
  }

  // Over the hole: the four walls.
  const double zc = std::clamp(z, -h, h);
  WallHit hit[4];
  for (int side = 0; side < 4; ++side) {
    const double s = kSideSign[side] * a;
    const Vec3 foot = side < 2 ? Vec3(s, v, zc) : Vec3(u, s, zc);
    const double d = (Vec3(u, v, z) - foot).norm();  // > 0: the centre is strictly inside
    if (d >= r) continue;
    hit[side].active = true;
    hit[side].distance_m = d;
    hit[side].foot_local = foot;
  }
  // Share the patch at each corner where both adjacent walls touch (see the header note).
  for (int sx = 0; sx < 2; ++sx) {
    for (int sy = 2; sy < 4; ++sy) {
      if (!hit[sx].active || !hit[sy].active) continue;
      const double ex = a - kSideSign[sy] * v;  // x-wall's contact point to the corner
      const double ey = a - kSideSign[sx] * u;  // y-wall's contact point to the corner
      const double sep = std::sqrt(ex * ex + ey * ey);
      const double chord = std::max(patch_chord_m(r, r - hit[sx].distance_m),
                                    patch_chord_m(r, r - hit[sy].distance_m));
      const double ratio = chord > 0 ? sep / chord : 2.0;
      const double share = std::clamp(2.0 - ratio, 0.0, 1.0);
      const double sum = ex + ey;
      const double fx = sum > 0 ? ey / sum : 0.5, fy = sum > 0 ? ex / sum : 0.5;
      hit[sx].weight *= 1.0 - share * fx;
      hit[sy].weight *= 1.0 - share * fy;
    }
  }
  for (int side = 0; side < 4; ++side) {
    // A weight of exactly 0 (the far wall at the rim next to a corner) carries no force.
    if (!hit[side].active || !(hit[side].weight > 0)) continue;
    const Vec3 n = (Vec3(u, v, z) - hit[side].foot_local) / hit[side].distance_m;
    const double w = hit[side].weight;
    emit(list, mesh_feature_id(MeshFeatureType::plate_wall, side, cell.i, cell.j), n,
         r - hit[side].distance_m, hole + hit[side].foot_local, r * w * w);
  }
}

}  // namespace sievelab
