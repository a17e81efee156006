#include "app/outputs/settle_progress.hpp"

#include <algorithm>
#include <cmath>

namespace sievelab {

std::string settle_progress_text(const SettleProgress& p, double wall_s) {
  const double rate = wall_s > 0 ? static_cast<double>(p.steps) / wall_s : 0;
  const double left_s = rate > 0 ? static_cast<double>(p.max_steps - std::min(p.steps, p.max_steps)) / rate : INFINITY;
  char fastest[48] = "not yet measured";
  if (p.fastest_mps >= 0) std::snprintf(fastest, sizeof fastest, "%.3g m/s", p.fastest_mps);
  char eta[32] = "?";
  if (std::isfinite(left_s)) {
    const long s = std::lround(left_s);
    std::snprintf(eta, sizeof eta, "%ld:%02ld", s / 60, s % 60);
  }
  char text[240];
  std::snprintf(text, sizeof text, "settling: %.3f s of at most %g s  fastest %s (at rest below %g)  %llu steps  %.0f steps/s  ETA <= %s",
                static_cast<double>(p.steps) * p.dt_s, p.max_s, fastest, p.rest_speed_mps,
                static_cast<unsigned long long>(p.steps), rate, eta);
  return text;
}

void SettleReporter::update(const SettleProgress& p) {
  if (mode_ == ProgressMode::none || (++calls_ & 15u) != 0) return;  // the clock every 16 steps
  const double now_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // a log: the first line after a second, then every 5 s
  if (now_s - last_s_ < (mode_ == ProgressMode::terminal ? 0.2 : shown_lines_ ? 5.0 : 1.0)) return;
  shown_lines_ = mode_ == ProgressMode::lines;
  last_s_ = now_s;
  if (mode_ == ProgressMode::terminal) {
    std::fprintf(stream_, "\r\033[K%s", settle_progress_text(p, now_s).c_str());
    shown_ = true;
  } else {
    std::fprintf(stream_, "%s\n", settle_progress_text(p, now_s).c_str());
  }
  std::fflush(stream_);
}

void SettleReporter::finish() {
  if (shown_) std::fputs("\n", stream_);
  shown_ = false;
  std::fflush(stream_);
}

}  // namespace sievelab
