#include "app/outputs/vtk_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "core/mesh/bead_mesh.hpp"

namespace sievelab {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kWirePointsPerPitch = 6;   // the wave has a period of two pitches: 12 points per period
constexpr int kColumnSides = 48;

// Lattice lines (k + 1/2) pitch for k = -n-1 .. n cover the column's circle.
int half_lines(const MeshGeometry& g) {
  return static_cast<int>(std::ceil(g.column_radius_m / g.pitch_m)) + 1;
}

// Half the length of a chord of the column's circle at distance `across` from its centre;
// 0 when the line misses the circle.
double half_chord_m(const MeshGeometry& g, double across) {
  const double r = g.column_radius_m;
  return std::abs(across) < r ? std::sqrt(r * r - across * across) : 0.0;
}

Vec3 along_axis(int axis, double along, double across, double z) {
  return axis == 0 ? Vec3(along, across, z) : Vec3(across, along, z);
}

void woven(VtkCells& c, const MeshGeometry& g, double zm) {
  const int n = half_lines(g);
  for (int axis = 0; axis < 2; ++axis)
    for (int index = -n - 1; index <= n; ++index) {
      const double across = (index + 0.5) * g.pitch_m, half = half_chord_m(g, across);
      if (half <= 0) continue;
      const int segments = std::max(2, static_cast<int>(std::ceil(2 * half / g.pitch_m * kWirePointsPerPitch)));
      std::vector<std::int64_t> ids;
      for (int s = 0; s <= segments; ++s) {
        const double kappa = -half + 2 * half * s / segments;
        ids.push_back(c.add_point(along_axis(axis, kappa, across, zm + woven_centre_z_m(g, axis, index, kappa)),
                                  0.5 * g.wire_m));
      }
      c.add_cell(kVtkPolyLine, ids);
    }
}

void plate(VtkCells& c, const MeshGeometry& g, double zm) {
  const int n = half_lines(g);
  const double h = 0.5 * g.wire_m, top = zm + g.top_z_m;
  for (int axis = 0; axis < 2; ++axis)
    for (int index = -n - 1; index <= n; ++index) {
      const double across = (index + 0.5) * g.pitch_m, half = half_chord_m(g, across);
      if (half <= 0) continue;
      c.add_cell(kVtkQuad, {c.add_point(along_axis(axis, -half, across - h, top), 0),
                            c.add_point(along_axis(axis, half, across - h, top), 0),
                            c.add_point(along_axis(axis, half, across + h, top), 0),
                            c.add_point(along_axis(axis, -half, across + h, top), 0)});
    }
}

void bead(VtkCells& c, const MeshGeometry& g, double zm) {
  const int n = half_lines(g);
  const int per_chain = (2 * n + 2) * g.beads_per_side;
  const double r = g.column_radius_m;
  for (int axis = 0; axis < 2; ++axis)
    for (int chain = -n - 1; chain <= n; ++chain)
      for (int k = -per_chain; k < per_chain; ++k) {
        if (axis == 1 && bead_is_node(g, std::abs(k))) continue;  // nodes belong to the x chains
        const Vec3 b = bead_centre_m(g, axis, chain, k);
        if (b.x() * b.x() + b.y() * b.y() > r * r) continue;
        c.add_cell(kVtkVertex, {c.add_point(b + Vec3(0, 0, zm), 0.5 * g.bead_diameter_m)});
      }
}

void floor(VtkCells& c, const MeshGeometry& g, double zm) {
  const double r = g.column_radius_m, top = zm + g.top_z_m;
  c.add_cell(kVtkQuad, {c.add_point({-r, -r, top}, 0), c.add_point({r, -r, top}, 0), c.add_point({r, r, top}, 0),
                        c.add_point({-r, r, top}, 0)});
}

void column(VtkCells& c, double radius_m, double z0_m, double z1_m) {
  std::vector<std::int64_t> low, high;
  for (int s = 0; s < kColumnSides; ++s) {
    const double a = 2 * kPi * s / kColumnSides;
    low.push_back(c.add_point({radius_m * std::cos(a), radius_m * std::sin(a), z0_m}, 0));
    high.push_back(c.add_point({radius_m * std::cos(a), radius_m * std::sin(a), z1_m}, 0));
  }
  for (int s = 0; s < kColumnSides; ++s) {
    const int t = (s + 1) % kColumnSides;
    c.add_cell(kVtkQuad, {low[s], low[t], high[t], high[s]});
  }
}

}  // namespace

std::int64_t VtkCells::add_point(const Vec3& p, double radius) {
  points.push_back(p);
  radius_m.push_back(radius);
  return static_cast<std::int64_t>(points.size()) - 1;
}

void VtkCells::add_cell(std::uint8_t type, const std::vector<std::int64_t>& point_ids) {
  connectivity.insert(connectivity.end(), point_ids.begin(), point_ids.end());
  offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  types.push_back(type);
}

VtkCells sieve_cells(const SieveDrawing& d, double mesh_z_m) {
  VtkCells c;
  const MeshGeometry& g = d.mesh;
  switch (g.kind) {
    case MeshKind::woven: woven(c, g, mesh_z_m); break;
    case MeshKind::plate: plate(c, g, mesh_z_m); break;
    case MeshKind::bead: bead(c, g, mesh_z_m); break;
    case MeshKind::floor: floor(c, g, mesh_z_m); break;
    case MeshKind::none: break;
  }
  if (d.column) column(c, d.column_radius_m, mesh_z_m, mesh_z_m + d.column_height_m);
  return c;
}

}  // namespace sievelab
