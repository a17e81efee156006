// Runs a sweep's child processes (`sievelab run ...`), at most `parallel` at once. Each child
// is in its own process group, so a Ctrl-C at the terminal reaches the sweep alone; the sweep
// then sends each running child one SIGINT (a run writes its partial outputs and exits 130;
// a second SIGINT would kill it outright), starts no more, and waits for them.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "app/sweep/sweep_grid.hpp"

namespace sievelab {

struct JobResult {
  enum class State { pending, done_before, ok, failed, interrupted, not_started };
  State state = State::pending;
  int exit_code = -1;  // the child's status (128 + signal when killed); -1 when it did not run
  double wall_s = 0;
  std::string describe() const;  // "ok", "failed (exit 3)", "interrupted", ...
};

struct RunnerSettings {
  int parallel = 1;
  bool quiet = false;
  std::string label;  // "sievelab sweep" (progress lines)
  // true: this job's outputs are already there from an earlier sweep; it is not run again
  std::function<bool(const SweepJob&)> already_done;
  // the file a child's stdout and stderr go to
  std::function<std::string(const SweepJob&)> log_path;
};

// One result per job, in job order. Returns with interrupted = true after a Ctrl-C (SIGINT or
// SIGTERM to the sweep).
std::vector<JobResult> run_jobs(const std::vector<SweepJob>& jobs, const RunnerSettings& settings, bool& interrupted);

// This process's executable (/proc/self/exe), for the children.
std::string own_executable();

}  // namespace sievelab
