// Progress of a run: a self-rewriting line on a terminal, plain periodic lines in a log
// (stdout not a terminal), nothing with --quiet.
#pragma once
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace sievelab {

enum class ProgressMode { none, terminal, lines };

// terminal when `stream` is a tty, lines otherwise; none when quiet.
ProgressMode choose_progress_mode(std::FILE* stream, bool quiet);

struct ProgressState {
  double sim_time_s = 0;
  double duration_s = 0;
  std::uint64_t steps = 0;
  double wall_s = 0;   // since stepping began
};

// "t 0.420/2.000 s  21.0%  5231 steps/s  rtf 0.052  ETA 0:30"
std::string progress_text(const ProgressState& state);

class ProgressReporter {
 public:
  ProgressReporter(ProgressMode mode, std::FILE* stream, double duration_s);
  void start();  // stepping begins now (rates and ETA are measured from here, not from settling)
  // Cheap to call every step: does nothing until the next report is due (a terminal: every
  // 0.2 s of wall time; lines: every 10 % of the run or 30 s, whichever comes first).
  void update(double sim_time_s, std::uint64_t steps);
  void finish(double sim_time_s, std::uint64_t steps);  // the last line, and a newline on a terminal
  void message(const std::string& text);                // a line of its own (clears the bar first)

 private:
  double wall_s() const;
  void print(const ProgressState& state, bool final_line);

  ProgressMode mode_;
  std::FILE* stream_;
  double duration_s_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double last_report_wall_s_ = 0;
  int last_decile_ = 0;
  bool bar_shown_ = false;
  std::uint32_t calls_ = 0;
};

}  // namespace sievelab
