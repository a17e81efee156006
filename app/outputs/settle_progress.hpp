// Progress of settling (Simulation::settle): the bed falls onto the closed shutter until no
// particle moves faster than the rest speed. Its end is not known ahead, so the line shows the
// fastest particle against the rest speed, the steps, and the worst case: the time left to the
// settling limit at the present rate.
//   "settling: 0.123 s of at most 5 s  fastest 0.532 m/s (at rest below 0.01)  12300 steps  4100 steps/s  ETA <= 0:29"
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

#include "app/outputs/progress.hpp"
#include "core/sim/simulation.hpp"

namespace sievelab {

std::string settle_progress_text(const SettleProgress& p, double wall_s);

class SettleReporter {
 public:
  SettleReporter(ProgressMode mode, std::FILE* stream) : mode_(mode), stream_(stream) {}
  // Cheap to call before every step: a terminal line every 0.2 s, a log line every 5 s.
  void update(const SettleProgress& p);
  void finish();  // ends a terminal line

 private:
  ProgressMode mode_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_s_ = 0;
  bool shown_ = false;        // a terminal line is open
  bool shown_lines_ = false;  // a log line was written
  unsigned calls_ = 0;
};

}  // namespace sievelab
