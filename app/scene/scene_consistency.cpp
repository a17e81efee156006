#include "app/scene/scene_consistency.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

#include "app/outputs/number_format.hpp"

namespace sievelab {

namespace {

double sphere_volume_m3(double diameter_m) { return std::numbers::pi * diameter_m * diameter_m * diameter_m / 6.0; }

std::string m(double x) { return format_number(x) + " m"; }

std::optional<SceneProblem> check_generated_bed(const Scene& s) {
  const ParticlesSection& p = s.particles;
  // nothing to simulate: every result would be the empty bed's (a residue written as 0)
  if (p.small_count <= 0 && p.large_count <= 0)
    return SceneProblem{"particles.small_count",
                        "no particles: particles.small_count and particles.large_count are 0 and the scene has no "
                        "[[particle]]",
                        "at least one particle: particles.small_count or particles.large_count above 0, or a "
                        "[[particle]] table",
                        {"particles.large_count"}};
  if (p.small_count > 0 && p.large_count > 0 && p.small_diameter_m >= p.large_diameter_m)
    return SceneProblem{"particles.small_diameter_m",
                        "small diameter " + m(p.small_diameter_m) + " is not below the large diameter " +
                            m(p.large_diameter_m),
                        "less than particles.large_diameter_m = " + m(p.large_diameter_m),
                        {"particles.large_diameter_m"}};
  if (!s.column.enabled) return std::nullopt;  // no column: the bed has no box to fit

  const double column_d = s.column.diameter_m;
  for (auto [key, count, d] : {std::tuple{"particles.large_diameter_m", p.large_count, p.large_diameter_m},
                               std::tuple{"particles.small_diameter_m", p.small_count, p.small_diameter_m}})
    if (count > 0 && d >= column_d)
      return SceneProblem{key, "a particle of " + m(d) + " does not fit the column of " + m(column_d),
                          "less than column.diameter_m = " + m(column_d), {"column.diameter_m"}};

  // The column above the mesh must hold the bed at random loose packing.
  const double column_m3 = std::numbers::pi * column_d * column_d / 4.0 * s.column.height_m;
  if (p.bed_volume_m3 > 0) {  // the counts follow the volume (core/sim/bed.hpp bed_counts)
    if (p.bed_volume_m3 / kLoosePackingFraction <= column_m3) return std::nullopt;
    return SceneProblem{"particles.bed_volume_m3",
                        format_number(p.bed_volume_m3) + " m3 of spheres need " +
                            format_number(p.bed_volume_m3 / kLoosePackingFraction) +
                            " m3 at random loose packing but the column holds " + format_number(column_m3) + " m3",
                        "at most " + format_number(column_m3 * kLoosePackingFraction) + " m3, or a larger column",
                        {"column.height_m", "column.diameter_m"}};
  }
  const double small_m3 = p.small_count * sphere_volume_m3(p.small_diameter_m);
  const double large_m3 = p.large_count * sphere_volume_m3(p.large_diameter_m);
  const double needed_m3 = (small_m3 + large_m3) / kLoosePackingFraction;
  if (needed_m3 <= column_m3) return std::nullopt;
  const bool large_dominates = large_m3 >= small_m3;
  const double one_m3 = sphere_volume_m3(large_dominates ? p.large_diameter_m : p.small_diameter_m);
  const double other_m3 = large_dominates ? small_m3 : large_m3;
  const double max_count = std::max(0.0, std::floor((column_m3 * kLoosePackingFraction - other_m3) / one_m3));
  return SceneProblem{
      large_dominates ? "particles.large_count" : "particles.small_count",
      std::to_string(p.small_count) + " small and " + std::to_string(p.large_count) +
          " large particles need " + format_number(needed_m3) + " m3 at random loose packing (" +
          format_number(kLoosePackingFraction) + ") but the column (column.diameter_m, column.height_m) holds " +
          format_number(column_m3) + " m3",
      "at most " + format_number(max_count) + (large_dominates ? " large" : " small") +
          " particles with these sizes and this column, or a larger column",
      {large_dominates ? "particles.small_count" : "particles.large_count", "column.height_m", "column.diameter_m",
       "particles.large_diameter_m", "particles.small_diameter_m"}};
}

std::optional<SceneProblem> check_explicit_particles(const Scene& s) {
  if (!s.column.enabled) return std::nullopt;
  const double column_r = s.column.diameter_m / 2.0;
  for (std::size_t i = 0; i < s.particle.size(); ++i) {
    const ExplicitParticle& q = s.particle[i];
    const double reach_m = std::hypot(q.position_m[0], q.position_m[1]) + q.diameter_m / 2.0;
    if (reach_m > column_r)
      return SceneProblem{"particle[" + std::to_string(i) + "].position_m",
                          "the particle reaches " + m(reach_m) + " from the axis, outside the column of radius " +
                              m(column_r),
                          "hypot(x, y) + diameter_m / 2 <= column.diameter_m / 2 (or column.enabled = false)",
                          {"particle[" + std::to_string(i) + "].diameter_m", "column.diameter_m"}};
  }
  return std::nullopt;
}

}  // namespace

std::optional<SceneProblem> find_inconsistency(const Scene& s) {
  const bool has_apertures =
      s.mesh.kind == MeshKind::woven || s.mesh.kind == MeshKind::plate || s.mesh.kind == MeshKind::bead;
  // The central aperture is centred on the axis (DESIGN.md); its corners, at w / sqrt(2), must
  // lie inside the column or no aperture counts for blocking.
  const double largest_aperture_m = s.column.diameter_m / std::numbers::sqrt2;
  if (has_apertures && s.column.enabled && s.mesh.aperture_m > largest_aperture_m)
    return SceneProblem{"mesh.aperture_m",
                        "aperture " + m(s.mesh.aperture_m) + " is larger than the column of " +
                            m(s.column.diameter_m) + " can hold",
                        "at most column.diameter_m / sqrt(2) = " + m(largest_aperture_m) +
                            " (the central aperture must lie wholly inside the column)",
                        {"column.diameter_m"}};
  return s.particle.empty() ? check_generated_bed(s) : check_explicit_particles(s);
}

}  // namespace sievelab
