// Tessellation of the sieves and the column (see stl_mesh.hpp for the conventions).
#include "app/export/stl_mesh.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>

#include "app/outputs/atomic_write.hpp"
#include "core/mesh/bead_mesh.hpp"

namespace sievelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

void add_quad(TriangleMesh& m, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

// Lattice lines k = -n-1..n at (k + 1/2) pitch: their outer faces reach beyond cover_radius_m
// (bench/peers/make_scene.py plate_stl).
int half_cells(const MeshGeometry& g, double cover_radius_m) {
  const double h = 0.5 * (g.kind == MeshKind::bead ? g.bead_diameter_m : g.wire_m);
  return std::max(0, static_cast<int>(std::ceil((cover_radius_m - 0.5 * g.pitch_m - h) / g.pitch_m)));
}

// Plate: bars of width = thickness d_m on the lines (k + 1/2) pitch. Every face is split on
// the bar/hole grid so the triangulation is conforming (bench/peers/make_scene.py plate_stl).
void plate(TriangleMesh& m, const MeshGeometry& g, double cover_radius_m) {
  const int n = half_cells(g, cover_radius_m);
  const double h = 0.5 * g.wire_m, top = g.top_z_m, bot = g.bottom_z_m;
  std::vector<double> edges;
  for (int k = -n - 1; k <= n; ++k) {
    const double c = (k + 0.5) * g.pitch_m;
    edges.push_back(c - h);
    edges.push_back(c + h);
  }
  const std::size_t strips = edges.size() - 1;  // even index: bar, odd: hole
  for (std::size_t i = 0; i < strips; ++i) {
    for (std::size_t j = 0; j < strips; ++j) {
      const double x0 = edges[i], x1 = edges[i + 1], y0 = edges[j], y1 = edges[j + 1];
      if (i % 2 == 1 && j % 2 == 1) {  // a hole: its four walls
        add_quad(m, {x0, y0, bot}, {x0, y0, top}, {x0, y1, top}, {x0, y1, bot});
        add_quad(m, {x1, y1, bot}, {x1, y1, top}, {x1, y0, top}, {x1, y0, bot});
        add_quad(m, {x1, y0, bot}, {x1, y0, top}, {x0, y0, top}, {x0, y0, bot});
        add_quad(m, {x0, y1, bot}, {x0, y1, top}, {x1, y1, top}, {x1, y1, bot});
        continue;
      }
      add_quad(m, {x0, y0, top}, {x1, y0, top}, {x1, y1, top}, {x0, y1, top});
      add_quad(m, {x0, y0, bot}, {x0, y1, bot}, {x1, y1, bot}, {x1, y0, bot});
    }
  }
  const double lo = edges.front(), hi = edges.back();
  for (std::size_t i = 0; i < strips; ++i) {  // the outer side faces
    const double a0 = edges[i], a1 = edges[i + 1];
    add_quad(m, {lo, a1, bot}, {lo, a1, top}, {lo, a0, top}, {lo, a0, bot});
    add_quad(m, {hi, a0, bot}, {hi, a0, top}, {hi, a1, top}, {hi, a1, bot});
    add_quad(m, {a0, lo, bot}, {a0, lo, top}, {a1, lo, top}, {a1, lo, bot});
    add_quad(m, {a1, hi, bot}, {a1, hi, top}, {a0, hi, top}, {a0, hi, bot});
  }
}

// Woven: wire `index` along `axis` lies at (index + 1/2) pitch across, its centre line z from
// woven_centre_z_m. Sections are n-gons in the plane normal to the line; the step along the
// wire keeps the chord error of the wave z = p sin(q kappa) (curvature p q^2 at most) below
// the bound: a chord of length s on a curve of radius rho deviates s^2 / (8 rho).
void woven(TriangleMesh& m, const MeshGeometry& g, double cover_radius_m, double chord_error_m) {
  const int n = half_cells(g, cover_radius_m);
  const double r = 0.5 * g.wire_m;
  const int sides = polygon_sides_for_chord_error(r, chord_error_m);
  const double curvature = g.wave_amplitude_m * g.wave_number_prad * g.wave_number_prad;
  const double max_step = curvature > 0 ? std::sqrt(8.0 * chord_error_m / curvature) : g.pitch_m;
  const double lo = -(n + 0.5) * g.pitch_m - r, hi = (n + 0.5) * g.pitch_m + r;
  const int steps = static_cast<int>(std::ceil((hi - lo) / max_step));
  for (int axis = 0; axis < 2; ++axis) {
    for (int index = -n - 1; index <= n; ++index) {
      const double across = (index + 0.5) * g.pitch_m;
      std::vector<std::vector<Vec3>> rings;
      for (int s = 0; s <= steps; ++s) {
        const double kappa = lo + (hi - lo) * s / steps;
        const double z = woven_centre_z_m(g, axis, index, kappa);
        const double slope = (woven_centre_z_m(g, axis, index, kappa + 1e-7) -
                              woven_centre_z_m(g, axis, index, kappa - 1e-7)) / 2e-7;
        const Vec3 along = axis == 0 ? Vec3(1, 0, slope).normalized() : Vec3(0, 1, slope).normalized();
        const Vec3 side = axis == 0 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
        const Vec3 up = along.cross(side).normalized();
        const Vec3 centre = axis == 0 ? Vec3(kappa, across, z) : Vec3(across, kappa, z);
        std::vector<Vec3> ring;
        for (int k = 0; k < sides; ++k) {
          const double phi = 2 * kPi * k / sides;
          ring.push_back(centre + r * (std::cos(phi) * side + std::sin(phi) * up));
        }
        rings.push_back(std::move(ring));
      }
      for (std::size_t s = 0; s + 1 < rings.size(); ++s)
        for (int k = 0; k < sides; ++k) {
          const int k1 = (k + 1) % sides;
          add_quad(m, rings[s][k], rings[s + 1][k], rings[s + 1][k1], rings[s][k1]);
        }
    }
  }
}

void sphere(TriangleMesh& m, const Vec3& c, double r, double chord_error_m) {
  const int sides = polygon_sides_for_chord_error(r, chord_error_m);
  const int rows = (sides + 1) / 2;
  auto point = [&](int row, int k) {
    const double theta = kPi * row / rows, phi = 2 * kPi * k / sides;
    return Vec3(c.x() + r * std::sin(theta) * std::cos(phi), c.y() + r * std::sin(theta) * std::sin(phi),
                c.z() + r * std::cos(theta));
  };
  for (int row = 0; row < rows; ++row)
    for (int k = 0; k < sides; ++k) {
      const Vec3 a = point(row, k), b = point(row + 1, k), cc = point(row + 1, k + 1), d = point(row, k + 1);
      if (row > 0) m.triangles.push_back({a, b, d});
      if (row + 1 < rows) m.triangles.push_back({b, cc, d});
    }
}

void beads(TriangleMesh& m, const MeshGeometry& g, double cover_radius_m, double chord_error_m) {
  const int n = half_cells(g, cover_radius_m);
  const int per_chain = (2 * n + 1) * g.beads_per_side;
  for (int axis = 0; axis < 2; ++axis)
    for (int chain = -n - 1; chain <= n; ++chain)
      for (int k = -(n + 1) * g.beads_per_side; k <= per_chain - (n + 1) * g.beads_per_side; ++k) {
        if (axis == 1 && bead_is_node(g, ((k % g.beads_per_side) + g.beads_per_side))) continue;
        sphere(m, bead_centre_m(g, axis, chain, k), 0.5 * g.bead_diameter_m, chord_error_m);
      }
}

}  // namespace

int polygon_sides_for_chord_error(double radius_m, double chord_error_m) {
  if (!(chord_error_m > 0) || !(radius_m > 0)) throw std::invalid_argument("chord error and radius must be > 0");
  if (chord_error_m >= radius_m) return 6;
  const int n = static_cast<int>(std::ceil(kPi / std::acos(1.0 - chord_error_m / radius_m)));
  return std::max(6, n);
}

TriangleMesh sieve_triangle_mesh(const MeshGeometry& g, double cover_radius_m, double chord_error_m) {
  TriangleMesh m{"sieve", {}};
  switch (g.kind) {
    case MeshKind::plate: plate(m, g, cover_radius_m); break;
    case MeshKind::woven: woven(m, g, cover_radius_m, chord_error_m); break;
    case MeshKind::bead: beads(m, g, cover_radius_m, chord_error_m); break;
    case MeshKind::floor: {
      const double s = cover_radius_m * 1.05, z = g.top_z_m;
      add_quad(m, {-s, -s, z}, {s, -s, z}, {s, s, z}, {-s, s, z});
      break;
    }
    case MeshKind::none: break;
  }
  return m;
}

TriangleMesh column_triangle_mesh(double radius_m, double z0_m, double z1_m, double chord_error_m) {
  TriangleMesh m{"column", {}};
  const int sides = polygon_sides_for_chord_error(radius_m, chord_error_m);
  for (int k = 0; k < sides; ++k) {
    const double p0 = 2 * kPi * k / sides, p1 = 2 * kPi * (k + 1) / sides;
    const Vec3 a(radius_m * std::cos(p0), radius_m * std::sin(p0), z0_m);
    const Vec3 b(radius_m * std::cos(p1), radius_m * std::sin(p1), z0_m);
    add_quad(m, a, Vec3(a.x(), a.y(), z1_m), Vec3(b.x(), b.y(), z1_m), b);
  }
  return m;
}

void write_ascii_stl(const TriangleMesh& mesh, const std::filesystem::path& path) {
  std::ostringstream out;
  out << std::setprecision(9) << "solid " << mesh.name << "\n";
  for (const StlTriangle& t : mesh.triangles) {
    Vec3 n = (t.b - t.a).cross(t.c - t.a);
    if (n.norm() > 0) n.normalize();
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (const Vec3* v : {&t.a, &t.b, &t.c}) out << "      vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid " << mesh.name << "\n";
  write_file_atomically(path, out.str());
}

}  // namespace sievelab
