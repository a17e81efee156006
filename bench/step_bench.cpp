// sievelab_bench_step: Google Benchmark of one step of the bench scene (bench_scene.hpp):
// the paper's settled bed on a vibrating solid floor at dt = 1e-5 s, on 1 and 2 threads;
// the woven, plate and bead sieves; N = 844, 8,440 and 84,400 in wider columns; and the
// yardsticks of specialisation: the same floor scene through the generic pass (every feature
// tested at run time, World::generic_step) and a frictionless bed.
// Counters: particle_steps_per_s and realtime_factor (simulated s per wall s), both per wall
// second. Settled beds are cached as text in SIEVELAB_BENCH_CACHE (default: the build's bench
// folder); the first run settles them (minutes for 84,400).
//   sievelab_bench_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <map>
#include <string>

#include "bench/bench_scene.hpp"
#include "core/sim/world.hpp"
#include "core/util/cpu_clones.hpp"

using namespace sievelab;

namespace {

std::string cache_dir() {
  if (const char* env = std::getenv("SIEVELAB_BENCH_CACHE")) return env;
#ifdef SIEVELAB_BENCH_CACHE_DIR
  return SIEVELAB_BENCH_CACHE_DIR;
#else
  return ".";
#endif
}

enum Variant { kSpecialised = 0, kGeneric = 1, kFrictionless = 2 };

const std::vector<ExplicitParticle>& bed(MeshKind kind, int scale) {
  static std::map<std::pair<int, int>, std::vector<ExplicitParticle>> beds;
  auto& b = beds[{static_cast<int>(kind), scale}];
  if (b.empty()) b = bench::settled_bed(kind, scale, cache_dir(), 2);
  return b;
}

// Args: mesh kind, scale K (N = 844 K), threads, variant.
void BM_Step(benchmark::State& state) {
  const auto kind = static_cast<MeshKind>(state.range(0));
  const int scale = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const auto variant = static_cast<Variant>(state.range(3));
  Scene scene = bench::bench_scene(kind, scale);
  scene.particle = bed(kind, scale);
  if (variant == kFrictionless) scene.contact.friction_particle = scene.contact.friction_wall = 0;
  Simulation sim(scene, SimulationOptions{threads, false});
  sim.world().generic_step = variant == kGeneric;
  // past the first contacts with the sieve (a sieve's bed starts 1 mm above it)
  const int warmup = 300;  // the first steps from a loaded bed cost twice as much (every contact new)
  for (int k = 0; k < warmup; ++k) sim.step();
  double particle_steps = 0;
  for (auto _ : state) {
    particle_steps += sim.particle_count();
    sim.step();
  }
  state.counters["particle_steps_per_s"] = benchmark::Counter(particle_steps, benchmark::Counter::kIsRate);
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * sim.world().model.dt_s, benchmark::Counter::kIsRate);
  state.counters["n"] = sim.particle_count();
  state.SetLabel(std::string(to_string(kind)) + (variant == kGeneric ? " generic" : variant == kFrictionless ? " mu=0" : ""));
}

constexpr int kFloor = static_cast<int>(MeshKind::floor);
constexpr int kWoven = static_cast<int>(MeshKind::woven);
constexpr int kPlate = static_cast<int>(MeshKind::plate);
constexpr int kBead = static_cast<int>(MeshKind::bead);

// The headline: the settled bed on a vibrating floor, 1 and 2 threads.
BENCHMARK(BM_Step)->ArgNames({"mesh", "K", "threads", "variant"})
    ->Args({kFloor, 1, 1, kSpecialised})->Args({kFloor, 1, 2, kSpecialised})
    ->UseRealTime()->MinTime(1.0);
// The sieves.
BENCHMARK(BM_Step)->ArgNames({"mesh", "K", "threads", "variant"})
    ->Args({kWoven, 1, 1, kSpecialised})->Args({kWoven, 1, 2, kSpecialised})
    ->Args({kPlate, 1, 1, kSpecialised})->Args({kBead, 1, 1, kSpecialised})
    ->UseRealTime()->MinTime(1.0);
// What specialising buys: the floor through the generic pass; friction off.
BENCHMARK(BM_Step)->ArgNames({"mesh", "K", "threads", "variant"})
    ->Args({kFloor, 1, 1, kGeneric})->Args({kFloor, 1, 1, kFrictionless})
    ->UseRealTime()->MinTime(1.0);
// Cost against N: 844, 8,440 and 84,400 particles in columns of 1x, 10x and 100x the area,
// each over the same window, one vibration cycle (1/28 s: 3,571 steps) after the warm-up.
// The bed's contacts change over a cycle (it rests on the floor, is thrown, lands): a fixed
// number of steps at each N, not a minimum time, compares the same motion.
constexpr int kCycleSteps = 3571;
BENCHMARK(BM_Step)->ArgNames({"mesh", "K", "threads", "variant"})
    ->Args({kFloor, 1, 1, kSpecialised})->Args({kFloor, 1, 2, kSpecialised})
    ->Args({kFloor, 10, 1, kSpecialised})->Args({kFloor, 10, 2, kSpecialised})
    ->Args({kFloor, 100, 1, kSpecialised})->Args({kFloor, 100, 2, kSpecialised})
    ->UseRealTime()->Iterations(kCycleSteps);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("sievelab_cpu_path", cpu_clone_in_use());  // which build of the hot loops
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
