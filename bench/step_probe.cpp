// sievelab_step_probe: the bench scene timed in sievelab, one result line in the peers' format
// (bench/peers/peer_lib.sh), so bench/run_bench.sh can print both codes side by side.
//   sievelab_step_probe --mesh floor --scale 1 --threads 1 --timed-s 0.2
//   sievelab_step_probe --dump settled.1.dump      # start from a peer's settled bed (LIGGGHTS write_dump)
//   sievelab_step_probe --dump settled.1.dump --scale 100 --write-bed DIR/settled-bed-x100.txt --reps 0
//                                                   # make it the cached bed of sievelab_bench_step
// Only the vibrated run is timed (like the peers' "Loop time"); building the bed and settling
// are not. Under valgrind --tool=callgrind --instr-atstart=no only the timed steps are counted.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "bench/bench_scene.hpp"
#include "core/sim/world.hpp"
#include "core/util/cpu_clones.hpp"

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

using namespace sievelab;

namespace {

// LIGGGHTS "write_dump ... custom id type radius x y z vx vy vz omegax omegay omegaz".
bool read_dump(const std::string& path, std::vector<ExplicitParticle>& out) {
  std::ifstream f(path);
  std::string line;
  std::vector<std::string> cols;
  while (std::getline(f, line)) {
    if (line.rfind("ITEM: ATOMS", 0) == 0) {
      std::istringstream is(line.substr(11));
      for (std::string c; is >> c;) cols.push_back(c);
      break;
    }
  }
  if (cols.empty()) return false;
  std::vector<std::pair<long, ExplicitParticle>> rows;
  while (std::getline(f, line)) {
    std::istringstream is(line);
    ExplicitParticle e;
    long id = 0;
    double v;
    for (const std::string& c : cols) {
      if (!(is >> v)) break;
      if (c == "id") id = static_cast<long>(v);
      else if (c == "radius") e.diameter_m = 2 * v;
      else if (c == "x") e.position_m[0] = v;
      else if (c == "y") e.position_m[1] = v;
      else if (c == "z") e.position_m[2] = v;
      else if (c == "vx") e.velocity_mps[0] = v;
      else if (c == "vy") e.velocity_mps[1] = v;
      else if (c == "vz") e.velocity_mps[2] = v;
      else if (c == "omegax") e.angular_velocity_rps[0] = v;
      else if (c == "omegay") e.angular_velocity_rps[1] = v;
      else if (c == "omegaz") e.angular_velocity_rps[2] = v;
    }
    if (!line.empty()) rows.emplace_back(id, e);
  }
  std::sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  out.clear();
  for (auto& r : rows) out.push_back(r.second);
  return !out.empty();
}

double cpu_seconds() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec + 1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

double load1() {
  std::ifstream f("/proc/loadavg");
  double l = 0;
  f >> l;
  return l;
}

// The first block's part of the particles as the list was last cut (core/sim/block_balance.hpp:
// 0.5 but where the threads run at different speeds).
double first_block_share(const VerletList& list) {
  const double n = list.block_start.back();
  return n > 0 ? list.block_start[1] / n : 0.0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string mesh = "floor", dump, cache_dir = ".", write_bed;
  int scale = 1, threads = 1, reps = 1;
  bool generic = false, frictionless = false, stage_times = false;
  double timed_s = 0.2, warmup_s = 0;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    auto next = [&]() -> std::string {
      if (a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", k.c_str()); std::exit(2); }
      return argv[++a];
    };
    if (k == "--mesh") mesh = next();
    else if (k == "--scale") scale = std::stoi(next());
    else if (k == "--threads") threads = std::stoi(next());
    else if (k == "--timed-s") timed_s = std::stod(next());
    else if (k == "--warmup-s") warmup_s = std::stod(next());  // untimed steps first (new contacts' start-up)
    else if (k == "--reps") reps = std::stoi(next());
    else if (k == "--dump") dump = next();
    else if (k == "--cache-dir") cache_dir = next();
    else if (k == "--write-bed") write_bed = next();
    else if (k == "--generic") generic = true;            // the generic force pass (World::generic_step)
    else if (k == "--frictionless") frictionless = true;  // friction_particle = friction_wall = 0
    else if (k == "--stage-times") stage_times = true;    // the timed steps' stages (stage_times.hpp), ns per particle-step
    else {
      std::fprintf(stderr,
                   "usage: %s [--mesh floor|woven|plate|bead|none] [--scale K] [--threads N] [--timed-s T] [--warmup-s W]\n"
                   "          [--reps R] [--dump LIGGGHTS_DUMP] [--cache-dir DIR] [--write-bed FILE]\n"
                   "          [--generic] [--frictionless] [--stage-times]\n", argv[0]);
      return k == "-h" || k == "--help" ? 0 : 2;
    }
  }
  MeshKind kind;
  if (!parse_mesh_kind(mesh, kind)) { std::fprintf(stderr, "unknown mesh kind '%s'\n", mesh.c_str()); return 2; }
  std::vector<ExplicitParticle> bed;
  if (!dump.empty()) {
    if (!read_dump(dump, bed)) { std::fprintf(stderr, "cannot read the dump '%s'\n", dump.c_str()); return 2; }
  } else {
    bed = bench::settled_bed(kind, scale, cache_dir, 2);
  }
  if (!write_bed.empty()) bench::write_bed(write_bed, bed);
  Scene scene = bench::bench_scene(kind, scale);
  const std::size_t n_bed = bed.size();
  scene.particle = std::move(bed);  // (one copy less in the peak RSS)
  if (frictionless) scene.contact.friction_particle = scene.contact.friction_wall = 0;
  for (int rep = 1; rep <= reps; ++rep) {
    Simulation sim(scene, SimulationOptions{threads, false});
    sim.world().generic_step = generic;
    const bench::BedStats st = bench::bed_stats(sim);  // the bed as it starts (the peers' SETTLED line)
    while (sim.time_s() + 0.5 * scene.time.dt_s < warmup_s) sim.step();
    const auto steps = static_cast<std::uint64_t>(timed_s / scene.time.dt_s + 0.5);
    double particle_steps = 0;
    const std::uint64_t builds0 = sim.world().state.neighbours.builds;
    sim.time_stages(stage_times);
    sim.reset_stage_times();
    CALLGRIND_START_INSTRUMENTATION;
    const double cpu0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < steps; ++k) {
      particle_steps += sim.particle_count();
      sim.step();
    }
    const auto t1 = std::chrono::steady_clock::now();
    const double cpu = cpu_seconds() - cpu0;
    CALLGRIND_STOP_INSTRUMENTATION;
    const double wall = std::chrono::duration<double>(t1 - t0).count();
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf("peer=sievelab scene=%s n=%zu scale=%d threads=%d steps=%llu dt_s=%g wall_s=%.4f "
                "particle_steps_per_s=%.4g realtime_factor=%.4f mean_height_m=%.5f contacts_per_particle=%.3f "
                "n_end=%d cpu_s=%.3f particle_steps_per_cpu_s=%.4g list_builds=%llu peak_rss_kib=%ld load1=%.2f run=%d cpu_path=%s "
                "first_block_share=%.3f\n",
                mesh.c_str(), n_bed, scale, sim.threads(), static_cast<unsigned long long>(steps),
                scene.time.dt_s, wall, particle_steps / wall, steps * scene.time.dt_s / wall, st.mean_height_m,
                st.contacts_per_particle, sim.particle_count(), cpu, particle_steps / cpu,
                static_cast<unsigned long long>(sim.world().state.neighbours.builds - builds0), ru.ru_maxrss, load1(), rep,
                cpu_clone_in_use(), first_block_share(sim.world().state.neighbours));
    if (stage_times) {
      std::printf("stages_ns_per_particle_step");
      for (int st = 0; st < kStageCount; ++st)
        std::printf(" %s=%.2f", stage_name(static_cast<Stage>(st)), 1e9 * sim.stage_times().seconds[st] / particle_steps);
      std::printf("\n");
    }
    std::fflush(stdout);
  }
  return 0;
}
