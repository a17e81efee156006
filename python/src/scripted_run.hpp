// A run driven from a script (the Python module): the scene as loaded, its Simulation, and the
// sampling of `sievelab run` (app/commands/run_command.cpp, vibrate): the bed settles, a sample
// at t = 0, then one at the first step at or past each k * output.every_s. Stepping this way
// gives the CLI's state and curve bit for bit for the same scene, whatever the calls' sizes.
// No Python here: the binding (module.cpp) adds the GIL and Ctrl-C around it.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "app/scene/scene_file.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

class ScriptedRun {
 public:
  // Builds the simulation (not settled). Throws SceneError and StabilityError as Simulation does.
  ScriptedRun(LoadedScene loaded, const SimulationOptions& options);

  const LoadedScene& loaded() const { return loaded_; }
  Simulation& simulation() { return sim_; }
  const Simulation& simulation() const { return sim_; }

  // Settles the bed (when the scene asks for it) and takes the sample at t = 0; once.
  void start();
  bool started() const { return started_; }

  // One step, then the sample when it is due (start() first when not started).
  void step();
  // Whether run_until(t_s) has steps left: the CLI's rule, t < t_s - dt / 2.
  bool before(double t_s) const;

  // Live vibration change, each value checked against its scene key (vibration.frequency_hz,
  // vibration.amplitude_m): check_vibration throws SceneFileError naming the key.
  static void check_vibration(double frequency_hz, double amplitude_m);
  void set_vibration(double frequency_hz, double amplitude_m);

  // The state file of `sievelab run` (OUT/state.bin): saved for this scene's identity, so a
  // state saved here resumes in the CLI and the other way round. Throws StateFileError.
  void save_state(const std::filesystem::path& path) const;
  void load_state(const std::filesystem::path& path);

 private:
  void schedule_next_sample();

  LoadedScene loaded_;
  Simulation sim_;
  std::string identity_;             // scene_identity: what state files are checked against
  bool started_ = false;
  std::uint64_t next_sample_ = 1;    // index k of the next sample time k * every_s
};

}  // namespace sievelab
