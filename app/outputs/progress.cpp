#include "app/outputs/progress.hpp"

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace sievelab {

ProgressMode choose_progress_mode(std::FILE* stream, bool quiet) {
  if (quiet) return ProgressMode::none;
  return isatty(fileno(stream)) ? ProgressMode::terminal : ProgressMode::lines;
}

namespace {

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const long total = std::lround(std::max(0.0, seconds));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

}  // namespace

std::string progress_text(const ProgressState& s) {
  const double percent = s.duration_s > 0 ? 100.0 * s.sim_time_s / s.duration_s : 100.0;
  const double steps_per_s = s.wall_s > 0 ? s.steps / s.wall_s : 0;
  const double rtf = s.wall_s > 0 ? s.sim_time_s / s.wall_s : 0;
  const double eta_s = rtf > 0 ? (s.duration_s - s.sim_time_s) / rtf : INFINITY;
  char text[160];
  std::snprintf(text, sizeof text, "t %.3f/%.3f s  %5.1f%%  %.0f steps/s  rtf %.3g  ETA %s", s.sim_time_s,
                s.duration_s, percent, steps_per_s, rtf, clock_text(eta_s).c_str());
  return text;
}

ProgressReporter::ProgressReporter(ProgressMode mode, std::FILE* stream, double duration_s)
    : mode_(mode), stream_(stream), duration_s_(duration_s) {}

void ProgressReporter::start() {
  start_ = std::chrono::steady_clock::now();
  last_report_wall_s_ = 0;
  last_decile_ = 0;
}

double ProgressReporter::wall_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReporter::update(double sim_time_s, std::uint64_t steps) {
  if (mode_ == ProgressMode::none || (++calls_ & 63u) != 0) return;  // the clock every 64 steps
  const double now_s = wall_s();
  const ProgressState state{sim_time_s, duration_s_, steps, now_s};
  if (mode_ == ProgressMode::terminal) {
    if (now_s - last_report_wall_s_ < 0.2) return;
  } else {
    const int decile = duration_s_ > 0 ? static_cast<int>(10.0 * sim_time_s / duration_s_) : 10;
    if (decile <= last_decile_ && now_s - last_report_wall_s_ < 30.0) return;
    last_decile_ = std::max(decile, last_decile_);
  }
  last_report_wall_s_ = now_s;
  print(state, false);
}

void ProgressReporter::finish(double sim_time_s, std::uint64_t steps) {
  if (mode_ == ProgressMode::none) return;
  print({sim_time_s, duration_s_, steps, wall_s()}, true);
}

void ProgressReporter::message(const std::string& text) {
  if (mode_ == ProgressMode::none) return;
  if (bar_shown_) std::fputs("\r\033[K", stream_);
  bar_shown_ = false;
  std::fprintf(stream_, "%s\n", text.c_str());
  std::fflush(stream_);
}

void ProgressReporter::print(const ProgressState& state, bool final_line) {
  if (mode_ == ProgressMode::terminal) {
    constexpr int kBarWidth = 24;
    const double fraction = state.duration_s > 0 ? std::clamp(state.sim_time_s / state.duration_s, 0.0, 1.0) : 1.0;
    const int filled = static_cast<int>(fraction * kBarWidth);
    const std::string bar = std::string(filled, '#') + std::string(kBarWidth - filled, '.');
    std::fprintf(stream_, "\r\033[K[%s] %s%s", bar.c_str(), progress_text(state).c_str(), final_line ? "\n" : "");
    bar_shown_ = !final_line;
  } else {
    std::fprintf(stream_, "%s\n", progress_text(state).c_str());
  }
  std::fflush(stream_);
}

}  // namespace sievelab
