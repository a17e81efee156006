#include "app/report/report_snapshot.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

#include "app/commands/run_resume.hpp"
#include "app/outputs/state_io.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

namespace {

std::vector<double> numbers_of(const std::string& line) {
  std::vector<double> out;
  const char* p = line.c_str();
  while (*p) {
    char* end = nullptr;
    out.push_back(std::strtod(p, &end));
    if (end == p) return {};
    p = *end == ',' ? end + 1 : end;
  }
  return out;
}

// The lines of the last sample (first field = its time): the file is in time order.
std::vector<std::vector<double>> last_sample(const std::filesystem::path& path, double& t_s) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  t_s = NAN;
  while (std::getline(in, line)) {
    auto row = numbers_of(line);
    if (row.empty()) continue;
    if (row[0] != t_s) rows.clear(), t_s = row[0];
    rows.push_back(std::move(row));
  }
  return rows;
}

// The run's state.bin loaded into a Simulation of its scene (its own blocking map sampled
// again). The state is tied to the run's resolved scene, whose output.particles the report's
// own sweep may have set for the first seed: both are tried.
bool snapshot_from_state(const Scene& scene, const std::filesystem::path& run_dir, Snapshot& out, std::string* why) {
  const auto state = run_dir / kStateFileName;
  if (!std::filesystem::exists(state)) {
    if (why) *why = state.string() + " is missing";
    return false;
  }
  Scene quiet = scene;
  quiet.particles.settle = false;
  for (const bool particles : {scene.output.particles, !scene.output.particles}) {
    Scene identity = scene;
    identity.output.particles = particles;
    try {
      Simulation sim(quiet, SimulationOptions{1, true});
      load_state_file(sim, state, scene_identity(identity));
      sim.sample();
      out = sim.snapshot();
      return true;
    } catch (const std::exception& e) {
      if (why) *why = state.string() + ": " + e.what();
    }
  }
  return false;
}

}  // namespace

bool final_snapshot(const Scene& scene, const std::filesystem::path& run_dir, Snapshot& out, std::string* why) {
  std::string state_why;
  if (snapshot_from_state(scene, run_dir, out, &state_why)) return true;
  const auto particles_csv = run_dir / "particles.csv";
  if (!std::filesystem::exists(particles_csv)) {
    if (why) *why = state_why + "; and " + particles_csv.string() + " is missing";
    return false;
  }
  try {
    // A Simulation of the scene, not settled and never stepped, gives the sieve, the column
    // and the countable apertures exactly as the run had them.
    Scene quiet = scene;
    quiet.particles.settle = false;
    out = Simulation(quiet, SimulationOptions{1, true}).snapshot();
  } catch (const std::exception& e) {
    if (why) *why = std::string("scene: ") + e.what();
    return false;
  }
  double t_s = NAN;
  const auto rows = last_sample(particles_csv, t_s);  // t_s,id,x,y,z,vx,vy,vz,wx,wy,wz,radius_m
  if (rows.empty()) {
    if (why) *why = particles_csv.string() + ": no samples";
    return false;
  }
  out.t_s = t_s;
  out.x_m.clear(), out.y_m.clear(), out.z_m.clear(), out.radius_m.clear(), out.speed_mps.clear();
  out.size_class.clear(), out.id.clear();
  // small and large told apart halfway between the two diameters
  const double split_radius_m = 0.25 * (scene.particles.small_diameter_m + scene.particles.large_diameter_m);
  for (const auto& r : rows) {
    if (r.size() < 12) continue;
    out.id.push_back(static_cast<std::uint32_t>(r[1]));
    out.x_m.push_back(static_cast<float>(r[2]));
    out.y_m.push_back(static_cast<float>(r[3]));
    out.z_m.push_back(static_cast<float>(r[4]));
    out.speed_mps.push_back(static_cast<float>(std::sqrt(r[5] * r[5] + r[6] * r[6] + r[7] * r[7])));
    out.radius_m.push_back(static_cast<float>(r[11]));
    out.size_class.push_back(r[11] > split_radius_m ? SizeClass::large : SizeClass::small);
  }
  // z = A sin(2 pi F t): a run of the CLI keeps F and A fixed
  out.mesh_z_m = scene.vibration.amplitude_m * std::sin(2 * std::numbers::pi * scene.vibration.frequency_hz * t_s);
  double blocking_t = NAN;
  const auto blocked = last_sample(run_dir / "blocking.csv", blocking_t);  // t_s,i,j,x_m,y_m,blocked,particle,since
  std::map<std::pair<int, int>, const std::vector<double>*> by_cell;
  if (blocking_t == t_s)
    for (const auto& b : blocked)
      if (b.size() >= 8 && b[5] != 0) by_cell[{static_cast<int>(b[1]), static_cast<int>(b[2])}] = &b;
  for (ApertureState& a : out.apertures) {
    const auto it = by_cell.find({a.index.i, a.index.j});
    a.blocked = it != by_cell.end();
    if (a.blocked) {
      a.particle_id = static_cast<std::uint32_t>((*it->second)[6]);
      a.blocked_since_s = (*it->second)[7];
    }
  }
  out.latest.t_s = t_s;
  out.latest.blocked_apertures = static_cast<int>(by_cell.size());
  return true;
}

}  // namespace sievelab
