// CPU-side triangle geometry of what is drawn besides the particles: the sieve as the
// MeshGeometry describes it (woven wires as tubes along their undulating centre lines, plate
// bars as boxes, a floor disc; bead chains as spheres for the impostor pass), the column wall
// and the blocked-aperture highlights. All in the mesh frame (z from the mesh mid-plane at
// rest); the renderer adds the vibration displacement with a model matrix.
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/mesh.hpp"

namespace sievelab {

struct TriangleMesh {
  std::vector<float> vertices;         // (n x 6): position_m xyz, unit normal xyz
  std::vector<std::uint32_t> indices;  // (m x 3) triangles

  std::uint32_t add_vertex(const Eigen::Vector3f& position_m, const Eigen::Vector3f& normal);
  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  std::size_t vertex_count() const { return vertices.size() / 6; }
};

struct SieveModel {
  TriangleMesh surface;                // wires / bars / floor
  std::vector<Eigen::Vector4f> beads;  // bead mesh: centre_m xyz, radius_m
  // surface is closed and every triangle winds counter-clockwise seen from outside (the woven
  // tubes, capped at the column): its back faces are hidden wherever nothing cuts it open
  bool closed = false;
};

// How finely a woven wire's tube is cut: sides around it, samples of its centre line per pitch
// (a wider column than the paper's 0.2 m gets fewer still: sieve_model.cpp).
struct WireDetail {
  int sides = 8;
  int samples_per_pitch = 4;
  bool operator==(const WireDetail&) const = default;
};

// The detail for woven wires `wire_px` pixels thick on screen. From 6 px up, 8 sides and 4
// samples per pitch; thinner, 6 and 3, whose silhouette and chords of the crimped centre line
// stray from the true tube by r (1 - cos 30 deg) = 0.13 r and p (1 - cos 30 deg) = 0.13 p (p,
// the crimp amplitude, about r): under half a pixel there, and 57 % of the triangles (the
// default window's frame under llvmpipe: the bed 13 % fewer instructions).
WireDetail wire_detail_for(double wire_px);

// The sieve within clip_radius_m of the axis (the column's inside), or nothing for kind none.
SieveModel build_sieve_model(const MeshGeometry& mesh, double clip_radius_m, WireDetail detail = {});

// Open cylinder wall of the column standing on the mesh mid-plane; its triangles wind
// counter-clockwise seen from outside.
TriangleMesh build_column_wall(double radius_m, double height_m, int segments = 96);

// A flat square of side `side_m` centred on (x, y) at height z (facing up): an aperture's
// highlight.
void append_square(TriangleMesh& mesh, float x_m, float y_m, float z_m, float side_m);

}  // namespace sievelab
