// The sieve and the column as triangle meshes (ASCII STL) for DEM codes that take mesh walls
// (LIGGGHTS fix mesh/surface). Everything is in sievelab's world frame at rest: the sieve's
// mid-plane at z = 0 (core/mesh/mesh.hpp's mesh frame), metres.
//  - woven: each wire a tube of diameter d_m around its centre line (Eqs. 15-16,
//    woven_centre_z_m), polygon sections normal to the line, open ends at the sieve's edge;
//  - plate: the crossed square bars as one conforming box lattice (no T-junctions, no
//    overlapping coplanar faces; after bench/peers/make_scene.py plate_stl);
//  - bead: every bead a UV sphere;
//  - floor: a flat square; none: no triangles;
//  - column: an open cylinder, facets inscribed (the wall lies at most the chord error
//    inside the true circle).
// Chord error: the largest distance between a curved surface and its facets. A circle of
// radius r cut into n sides has r (1 - cos(pi / n)); we choose the smallest n with that at
// most chord_error_m (at least 6 sides).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/mesh/mesh.hpp"

namespace sievelab {

struct StlTriangle {
  Vec3 a, b, c;  // counter-clockwise seen from the side the particles are on
};

struct TriangleMesh {
  std::string name;
  std::vector<StlTriangle> triangles;
};

// Smallest polygon side count n >= 6 with radius_m (1 - cos(pi/n)) <= chord_error_m.
int polygon_sides_for_chord_error(double radius_m, double chord_error_m);

// The sieve, spanning the square of whole lattice cells that covers a circle of cover_radius_m.
TriangleMesh sieve_triangle_mesh(const MeshGeometry& g, double cover_radius_m, double chord_error_m);

// Open cylinder around the z axis from z0_m to z1_m, normals pointing inwards.
TriangleMesh column_triangle_mesh(double radius_m, double z0_m, double z1_m, double chord_error_m);

void write_ascii_stl(const TriangleMesh& mesh, const std::filesystem::path& path);  // throws std::runtime_error

}  // namespace sievelab
