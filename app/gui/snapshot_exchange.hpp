// The hand-off of published state from the simulation thread to the window: a lock-free
// triple buffer with a "fresh" flag (the scheme DEM-Engine hands buffers over with, see
// shared/STYLE.md). The writer always has a slot of its own to fill, the reader always has a
// slot of its own to read, and the third slot holds the newest published value. Neither side
// ever waits for the other: publishing never blocks a step, reading never waits for one.
//
//   writer (simulation thread)            reader (UI thread)
//   exchange.back() = make_value();       if (exchange.acquire()) use(exchange.front());
//   exchange.publish();
//
// Ownership is tracked by slot indices: the writer owns back_, the reader owns front_, and the
// atomic middle_ holds the third index plus the fresh bit. publish() swaps back_ with the
// middle (release: the slot's contents are visible before its index is); acquire() swaps
// front_ with the middle when it is fresh (acquire: it sees what the writer wrote). A value
// that is published twice before the reader looks is simply replaced: the UI wants the newest.
#pragma once
#include <array>
#include <atomic>
#include <cstdint>

namespace sievelab {

template <class T>
class TripleBuffer {
 public:
  TripleBuffer() = default;
  TripleBuffer(const TripleBuffer&) = delete;
  TripleBuffer& operator=(const TripleBuffer&) = delete;

  // Writer side (one thread): the slot to fill, then publish it.
  T& back() { return slots_[back_]; }
  void publish() {
    const std::uint8_t previous = middle_.exchange(static_cast<std::uint8_t>(back_ | kFresh), std::memory_order_acq_rel);
    back_ = previous & kIndexMask;
    published_.fetch_add(1, std::memory_order_relaxed);
  }

  // Reader side (one thread): takes the newest published value when there is one that it has
  // not seen; true when front() changed.
  bool acquire() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) return false;
    const std::uint8_t previous = middle_.exchange(front_, std::memory_order_acq_rel);
    front_ = previous & kIndexMask;
    return true;
  }
  // The reader's slot: the last value acquire() took (a default T before the first).
  const T& front() const { return slots_[front_]; }

  // How many values were published so far (either side; for statistics and tests).
  std::uint64_t published_count() const { return published_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::uint8_t kIndexMask = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t back_ = 0;   // the writer's
  std::uint8_t front_ = 1;  // the reader's
  std::atomic<std::uint8_t> middle_{2};
  std::atomic<std::uint64_t> published_{0};
};

}  // namespace sievelab
