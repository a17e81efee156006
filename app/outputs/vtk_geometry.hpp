// The sieve and the column as VTK cells for ParaView (--vtk): woven wires as poly-lines along
// their centre lines (Eqs. 15-16; a Tube filter on point data "radius" makes them round), plate
// bars as quads of their top faces, bead-mesh beads as vertices with their radius (Point
// Gaussian or Glyph by "radius"), the floor as one quad, the column as a ring of quads. Lab
// frame at the given mesh displacement, so a series of dumps shows the mesh moving.
#pragma once
#include <cstdint>
#include <vector>

#include "core/mesh/mesh.hpp"

namespace sievelab {

// VTK cell types (vtkCellType.h).
inline constexpr std::uint8_t kVtkVertex = 1;
inline constexpr std::uint8_t kVtkPolyLine = 4;
inline constexpr std::uint8_t kVtkQuad = 9;

// An unstructured grid: points with a radius each, cells by point index.
struct VtkCells {
  std::vector<Vec3> points;
  std::vector<double> radius_m;             // per point: wire or bead radius, 0 on faces
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;        // end of each cell in connectivity
  std::vector<std::uint8_t> types;

  std::int64_t add_point(const Vec3& p, double radius_m);
  void add_cell(std::uint8_t type, const std::vector<std::int64_t>& point_ids);
};

struct SieveDrawing {
  MeshGeometry mesh;
  bool column = true;
  double column_radius_m = 0.1;
  double column_height_m = 0.15;
};

// The sieve (and the column) displaced by mesh_z_m along z.
VtkCells sieve_cells(const SieveDrawing& drawing, double mesh_z_m);

}  // namespace sievelab
