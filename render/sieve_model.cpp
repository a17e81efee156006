#include "render/sieve_model.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>  // cross products

namespace sievelab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Half the chord of the clip circle at distance `offset` from the axis (0 outside it).
double half_chord(double clip_radius_m, double offset_m) {
  const double s = clip_radius_m * clip_radius_m - offset_m * offset_m;
  return s > 0 ? std::sqrt(s) : 0;
}

// Lattice lines (wire / bar / chain axes) at (k + 1/2) pitch that cross the clip circle.
std::vector<int> line_indices(double pitch_m, double clip_radius_m) {
  std::vector<int> out;
  const int n = static_cast<int>(std::ceil(clip_radius_m / pitch_m)) + 1;
  for (int k = -n; k <= n; ++k) {
    if (std::abs((k + 0.5) * pitch_m) < clip_radius_m) out.push_back(k);
  }
  return out;
}

// A flat cap closing a tube's end: a fan from the centre line's point to its ring of `sides`
// vertices (ring .. ring + sides - 1), facing along `outward`. The ring turns counter-clockwise
// seen from the tube's far end (tangent x across = binormal), so the start cap takes it backwards.
void append_tube_cap(TriangleMesh& out, const Eigen::Vector3f& centre, const Eigen::Vector3f& outward,
                     std::uint32_t ring, int sides, bool reverse) {
  const std::uint32_t first = static_cast<std::uint32_t>(out.vertex_count());
  for (int k = 0; k < sides; ++k) {
    const std::size_t at = 6 * (ring + static_cast<std::uint32_t>(k));
    out.add_vertex({out.vertices[at], out.vertices[at + 1], out.vertices[at + 2]}, outward);
  }
  const std::uint32_t hub = out.add_vertex(centre, outward);
  for (int k = 0; k < sides; ++k) {
    const std::uint32_t a = first + static_cast<std::uint32_t>(k), b = first + static_cast<std::uint32_t>((k + 1) % sides);
    if (reverse) out.add_triangle(hub, b, a);
    else out.add_triangle(hub, a, b);
  }
}

// A tube of radius r around the centre line of woven wire `index` along `axis`, closed at both
// ends, every triangle counter-clockwise seen from outside (so back faces can be culled).
void append_wire_tube(TriangleMesh& out, const MeshGeometry& g, int axis, int index, double clip_radius_m,
                      WireDetail detail) {
  // The detail (wire_detail_for): the default's 4 samples per pitch put the chords of the centre
  // line's sine (wavelength 2 pitches, amplitude p ~ d/2) within p (1 - cos(pi / 8)) = 0.08 p
  // of it, half a pixel at 1280 px across the paper's 0.2 m column. A wider column (a bench bed of
  // 84,400 spheres in 2 m) gets fewer, since a frame shows it smaller: the detail stays about a
  // pixel, and the model about 20 MB instead of several hundred.
  const double column_scale = std::max(1.0, clip_radius_m / 0.1);
  const int kSides = column_scale > 4 ? 4 : detail.sides;
  const int kSamplesPerPitch = std::max(2, static_cast<int>(std::lround(detail.samples_per_pitch / column_scale)));
  const double offset = (index + 0.5) * g.pitch_m;  // the wire's place across the lattice
  const double half_length = half_chord(clip_radius_m, offset);
  const int samples = std::max(2, static_cast<int>(std::ceil(2 * half_length / g.pitch_m * kSamplesPerPitch)) + 1);
  const float r = static_cast<float>(g.wire_m / 2);
  const std::uint32_t first = static_cast<std::uint32_t>(out.vertex_count());
  const Eigen::Vector3f across = axis == 0 ? Eigen::Vector3f(0, 1, 0) : Eigen::Vector3f(1, 0, 0);
  struct LinePoint {
    Eigen::Vector3f centre, tangent;
  };
  const auto point_at = [&](double kappa) {
    const double z = woven_centre_z_m(g, axis, index, kappa);
    const double h = 1e-3 * g.pitch_m;  // slope by central difference: follows any centre line
    const double slope = (woven_centre_z_m(g, axis, index, kappa + h) - woven_centre_z_m(g, axis, index, kappa - h)) / (2 * h);
    return LinePoint{axis == 0 ? Eigen::Vector3f(float(kappa), float(offset), float(z))
                               : Eigen::Vector3f(float(offset), float(kappa), float(z)),
                     (axis == 0 ? Eigen::Vector3f(1, 0, float(slope)) : Eigen::Vector3f(0, 1, float(slope))).normalized()};
  };
  for (int s = 0; s < samples; ++s) {
    const auto [centre, tangent] = point_at(-half_length + 2 * half_length * s / (samples - 1));
    const Eigen::Vector3f binormal = tangent.cross(across).normalized();
    for (int k = 0; k < kSides; ++k) {
      const float phi = static_cast<float>(2 * kPi * k / kSides);
      const Eigen::Vector3f normal = std::cos(phi) * across + std::sin(phi) * binormal;
      out.add_vertex(centre + r * normal, normal);
    }
  }
  for (int s = 0; s + 1 < samples; ++s) {
    for (int k = 0; k < kSides; ++k) {
      const std::uint32_t a = first + static_cast<std::uint32_t>(s * kSides + k);
      const std::uint32_t b = first + static_cast<std::uint32_t>(s * kSides + (k + 1) % kSides);
      out.add_triangle(a, b, a + kSides);
      out.add_triangle(b, b + kSides, a + kSides);
    }
  }
  for (const bool start : {true, false}) {
    const auto [centre, tangent] = point_at(start ? -half_length : half_length);
    const std::uint32_t ring = first + static_cast<std::uint32_t>(start ? 0 : (samples - 1) * kSides);
    append_tube_cap(out, centre, start ? Eigen::Vector3f(-tangent) : tangent, ring, kSides, start);
  }
}

// An axis-aligned box [lo, hi] with outward face normals.
void append_box(TriangleMesh& out, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = side ? 1.0f : -1.0f;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::uint32_t corner[4];
      for (int c = 0; c < 4; ++c) {
        Eigen::Vector3f p;
        p[axis] = side ? hi[axis] : lo[axis];
        p[u] = (c == 1 || c == 2) ? hi[u] : lo[u];
        p[v] = (c >= 2) ? hi[v] : lo[v];
        corner[c] = out.add_vertex(p, normal);
      }
      out.add_triangle(corner[0], corner[1], corner[2]);
      out.add_triangle(corner[0], corner[2], corner[3]);
    }
  }
}

void append_disc(TriangleMesh& out, float radius_m, float z_m, int segments) {
  const std::uint32_t centre = out.add_vertex({0, 0, z_m}, {0, 0, 1});
  for (int k = 0; k < segments; ++k) {
    const float phi = static_cast<float>(2 * kPi * k / segments);
    out.add_vertex({radius_m * std::cos(phi), radius_m * std::sin(phi), z_m}, {0, 0, 1});
  }
  for (int k = 0; k < segments; ++k) {
    out.add_triangle(centre, centre + 1 + static_cast<std::uint32_t>(k),
                     centre + 1 + static_cast<std::uint32_t>((k + 1) % segments));
  }
}

}  // namespace

std::uint32_t TriangleMesh::add_vertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
  return static_cast<std::uint32_t>(vertex_count() - 1);
}

void TriangleMesh::add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  indices.insert(indices.end(), {a, b, c});
}

WireDetail wire_detail_for(double wire_px) { return wire_px >= 6 ? WireDetail{8, 4} : WireDetail{6, 3}; }

SieveModel build_sieve_model(const MeshGeometry& g, double clip_radius_m, WireDetail detail) {
  SieveModel model;
  if (g.kind == MeshKind::none) return model;
  if (g.kind == MeshKind::floor) {
    append_disc(model.surface, static_cast<float>(clip_radius_m), static_cast<float>(g.top_z_m), 96);
    return model;
  }
  if (g.pitch_m <= 0) return model;
  const std::vector<int> lines = line_indices(g.pitch_m, clip_radius_m);
  for (int axis = 0; axis < 2; ++axis) {
    for (int index : lines) {
      const double offset = (index + 0.5) * g.pitch_m;
      const double half_length = half_chord(clip_radius_m, offset);
      if (g.kind == MeshKind::woven) {
        append_wire_tube(model.surface, g, axis, index, clip_radius_m, detail);
        model.closed = true;
      } else if (g.kind == MeshKind::plate) {
        const float a = static_cast<float>(offset - g.wire_m / 2), b = static_cast<float>(offset + g.wire_m / 2);
        const float l = static_cast<float>(half_length);
        const float z0 = static_cast<float>(g.bottom_z_m), z1 = static_cast<float>(g.top_z_m);
        if (axis == 0) append_box(model.surface, {-l, a, z0}, {l, b, z1});
        else append_box(model.surface, {a, -l, z0}, {b, l, z1});
      } else if (g.kind == MeshKind::bead && g.bead_spacing_m > 0) {
        // Beads along the chain at the spacing from a crossing ((i + 1/2) pitch) on; the
        // crossing beads are laid by the x-chains only so that none is drawn twice (the
        // layout of core/mesh/bead_mesh.hpp).
        const double r = g.bead_diameter_m / 2;
        const int n = static_cast<int>(std::ceil((half_length + g.pitch_m) / g.bead_spacing_m));
        for (int k = -n; k <= n; ++k) {
          const double along = 0.5 * g.pitch_m + k * g.bead_spacing_m;
          if (std::abs(along) > half_length) continue;
          const double from_crossing = std::remainder(along - 0.5 * g.pitch_m, g.pitch_m);
          if (axis == 1 && std::abs(from_crossing) < 1e-3 * g.bead_spacing_m) continue;
          const Eigen::Vector3f centre = axis == 0 ? Eigen::Vector3f(float(along), float(offset), 0)
                                                   : Eigen::Vector3f(float(offset), float(along), 0);
          model.beads.emplace_back(centre.x(), centre.y(), centre.z(), float(r));
        }
      }
    }
  }
  return model;
}

TriangleMesh build_column_wall(double radius_m, double height_m, int segments) {
  TriangleMesh wall;
  for (int k = 0; k <= segments; ++k) {
    const float phi = static_cast<float>(2 * kPi * k / segments);
    const Eigen::Vector3f normal(std::cos(phi), std::sin(phi), 0);
    const Eigen::Vector3f rim = static_cast<float>(radius_m) * normal;
    wall.add_vertex(rim, normal);
    wall.add_vertex(rim + Eigen::Vector3f(0, 0, static_cast<float>(height_m)), normal);
  }
  for (int k = 0; k < segments; ++k) {
    const std::uint32_t a = static_cast<std::uint32_t>(2 * k);
    wall.add_triangle(a, a + 2, a + 1);
    wall.add_triangle(a + 1, a + 2, a + 3);
  }
  return wall;
}

void append_square(TriangleMesh& mesh, float x_m, float y_m, float z_m, float side_m) {
  const float h = side_m / 2;
  const Eigen::Vector3f up(0, 0, 1);
  const std::uint32_t a = mesh.add_vertex({x_m - h, y_m - h, z_m}, up);
  const std::uint32_t b = mesh.add_vertex({x_m + h, y_m - h, z_m}, up);
  const std::uint32_t c = mesh.add_vertex({x_m + h, y_m + h, z_m}, up);
  const std::uint32_t d = mesh.add_vertex({x_m - h, y_m + h, z_m}, up);
  mesh.add_triangle(a, b, c);
  mesh.add_triangle(a, c, d);
}

}  // namespace sievelab
