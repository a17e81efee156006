// Ctrl-C (SIGINT), SIGTERM and SIGHUP (a closed terminal, a dropped ssh session) turned into a flag that a long loop polls between steps, so the
// loop stops cleanly and writes what it computed (a run: its partial CSVs, state.bin and
// summary.json, exit 130); the previous handlers come back on scope exit.
#pragma once
#include <signal.h>

#include <atomic>

namespace sievelab {

inline std::atomic<bool> g_interrupted{false};
extern "C" inline void on_interrupt_signal(int) { g_interrupted.store(true); }

class InterruptGuard {
 public:
  // kills: a second signal kills at once (the handler resets itself; `run`, whose settle may
  // not poll for a while). ignored: every signal only sets the flag (`sweep`, which passes one
  // SIGINT to each child and must outlive them).
  enum class Second { kills, ignored };
  explicit InterruptGuard(Second second) {
    g_interrupted.store(false);
    struct sigaction action {};
    action.sa_handler = on_interrupt_signal;
    action.sa_flags = second == Second::kills ? SA_RESETHAND : 0;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
    sigaction(SIGHUP, &action, &previous_hup_);
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
    sigaction(SIGHUP, &previous_hup_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
  struct sigaction previous_hup_ {};
};

}  // namespace sievelab
