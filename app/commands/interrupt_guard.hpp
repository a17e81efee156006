// Ctrl-C (SIGINT) and SIGTERM turned into a flag that a long loop polls between steps, so the
// loop stops cleanly and writes what it computed; the previous handlers come back on scope exit.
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
  }
  ~InterruptGuard() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace sievelab
