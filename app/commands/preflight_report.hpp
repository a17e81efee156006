// What `run` and `check` both do before a run's first step, with one text and one exit status
// each, so that `check` says what `run` would: the memory the scene needs against what the
// machine has (core/sim/memory_estimate.hpp), then the core's own refusals while the bed is
// built (core/sim/preflight.hpp: SceneError, exit 2; a dt above the critical step,
// StabilityError, exit 3), with the bed's placement shown as it goes.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "app/scene/scene_file.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

// Bytes this process may still allocate: the smaller of MemAvailable (/proc/meminfo) and what
// its cgroup's limit leaves (v2 memory.max - memory.current; v1 memory.limit_in_bytes -
// memory.usage_in_bytes) and the address-space limit (ulimit -v); 0 when none can be read
// (then nothing is refused).
std::uint64_t available_memory_bytes();

// "stopped at step S, particle P: what" (or ", no single particle").
std::string stop_text(const StabilityError& e);
// "file:line: key: what" of a SceneError, placed at the key's line.
std::string scene_error_text(const LoadedScene& loaded, const SceneError& e);

// What time.dt_s = "auto" picked and why (core/contact/resolved_step.hpp): the dt, the worst
// errors measured at it, the criterion that bound it; "" for a fixed dt.
std::string auto_time_step_text(const TimeStepReport& ts);

struct BuiltSimulation {
  std::optional<Simulation> sim;
  int status = 0;                        // kExitOk, or why there is no sim
  std::string message;                   // the refusal, without the command's prefix
  std::optional<StabilityError> stop;    // for a dt above the critical step (run writes a summary)
};

// Builds the simulation of loaded (memory first, then the core's pre-flight tests); progress
// of placing a large bed goes to stderr unless quiet.
BuiltSimulation build_simulation(const LoadedScene& loaded, const SimulationOptions& options, bool quiet);

}  // namespace sievelab
