#include "bench/bench_scene.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "core/mesh/mesh.hpp"
#include "core/sim/world.hpp"

namespace sievelab::bench {

Scene bench_scene(MeshKind kind, int scale) {
  Scene s;  // the paper's values (core/model/scene.hpp)
  s.name = "bench";
  s.mesh.kind = kind;
  s.time.dt_s = 1e-5;
  s.column.diameter_m = 0.20 * std::sqrt(static_cast<double>(scale));
  s.particles.small_count = 281 * scale;
  s.particles.large_count = 563 * scale;
  s.particles.seed = 1;
  return s;
}

bool read_bed(const std::string& path, std::vector<ExplicitParticle>& out) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return false;
  out.clear();
  ExplicitParticle e;
  while (std::fscanf(f, "%lf %lf %lf %lf %lf %lf %lf %lf %lf %lf", &e.position_m[0], &e.position_m[1],
                     &e.position_m[2], &e.velocity_mps[0], &e.velocity_mps[1], &e.velocity_mps[2],
                     &e.angular_velocity_rps[0], &e.angular_velocity_rps[1], &e.angular_velocity_rps[2],
                     &e.diameter_m) == 10)
    out.push_back(e);
  std::fclose(f);
  out.shrink_to_fit();  // (the bed's growth slack is not the simulator's memory)
  return !out.empty();
}

void write_bed(const std::string& path, const std::vector<ExplicitParticle>& bed) {
  const std::string tmp = path + ".part";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) return;
  for (const ExplicitParticle& e : bed)
    std::fprintf(f, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", e.position_m[0],
                 e.position_m[1], e.position_m[2], e.velocity_mps[0], e.velocity_mps[1], e.velocity_mps[2],
                 e.angular_velocity_rps[0], e.angular_velocity_rps[1], e.angular_velocity_rps[2], e.diameter_m);
  std::fclose(f);
  std::filesystem::rename(tmp, path);
}

std::vector<ExplicitParticle> settled_bed(MeshKind kind, int scale, const std::string& cache_dir, int threads) {
  std::vector<ExplicitParticle> bed;
  const std::string cache =
      cache_dir.empty() ? "" : cache_dir + "/settled-bed-x" + std::to_string(scale) + ".txt";
  // the floor's bed as settled on the shutter, shutter top at z = gap above the floor top (0)
  double shutter_top_m = 0;
  if (cache.empty() || !read_bed(cache, bed)) {
    Simulation sim(bench_scene(MeshKind::floor, scale), SimulationOptions{threads, false});
    shutter_top_m = sim.world().model.shutter_z_m;
    if (scale < 100) {
      sim.settle();  // until no particle moves faster than 1 cm/s
    } else {
      // 84,400 particles: Simulation::settle waits for the slowest corner of a 2 m column;
      // 0.3 s on the shutter (the peers' minimum settling time) leaves the bed at rest but for
      // a few rattlers, which the 1 mm drop to the floor and the first steps shake out anyway
      for (int k = 0; k < 30000; ++k) step_world(sim.world());
    }
    for (const auto& r : sim.particle_rows()) {
      ExplicitParticle e;
      e.position_m = {r.x_m, r.y_m, r.z_m - shutter_top_m};  // resting on z = 0
      e.velocity_mps = {r.vx_mps, r.vy_mps, r.vz_mps};
      e.angular_velocity_rps = {r.wx_rps, r.wy_rps, r.wz_rps};
      e.diameter_m = 2 * r.radius_m;
      bed.push_back(e);
    }
    if (!cache.empty()) write_bed(cache, bed);
  }
  // floor: resting on it; a sieve: on the shutter plane gap above its top, as a run starts
  const Scene s = bench_scene(kind, scale);
  const MeshGeometry g = make_mesh_geometry(s.mesh, 0.5 * s.column.diameter_m);
  const double base_m = kind == MeshKind::floor ? 0.0 : (std::isfinite(g.top_z_m) ? g.top_z_m : 0.0) + 1e-3;
  for (ExplicitParticle& e : bed) e.position_m[2] += base_m;
  return bed;
}

BedStats bed_stats(const Simulation& sim) {
  const World& w = sim.world();
  const Particles& p = w.state.particles;
  BedStats st;
  if (p.size() == 0) return st;
  const double top = std::isfinite(w.model.mesh.top_z_m) ? w.model.mesh.top_z_m : 0.0;
  const double zm = w.state.vibration.z_m();
  double z_sum = 0;
  for (std::size_t i = 0; i < p.size(); ++i) z_sum += p.z[i] - (zm + top);
  st.mean_height_m = z_sum / static_cast<double>(p.size());
  // the neighbour list holds every pair within reach, so contacts are among its pairs
  const VerletList& l = w.state.neighbours;
  std::size_t contacts = 0;
  for (std::size_t k = 0; k < l.pairs(); ++k) {
    const std::uint32_t i = l.owner[k], j = l.partner[k];
    const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
    const double rs = p.radius[i] + p.radius[j];
    contacts += dx * dx + dy * dy + dz * dz <= rs * rs;
  }
  st.contacts_per_particle = 2.0 * static_cast<double>(contacts) / static_cast<double>(p.size());
  return st;
}

}  // namespace sievelab::bench
