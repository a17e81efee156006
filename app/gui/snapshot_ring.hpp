// The replay scrubber's memory: the window's most recent snapshots, oldest dropped first, held
// within a fixed byte budget (64 MiB by default: a snapshot of the 844-particle bed takes about
// 33 KB, so some 2,000 snapshots, 10 s of simulated time at one per 5 ms). A recorded snapshot
// keeps what the 3D view draws (particles, mesh, apertures, the newest sample); its curve and
// cycle list are left out, since the plots hold those for the whole run.
#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>

#include "core/sim/snapshot.hpp"

namespace sievelab {

// Heap and inline bytes of a snapshot as the ring stores it.
std::size_t snapshot_bytes(const Snapshot& s);
// Field-by-field equality of the parts the ring keeps (bitwise for the floats).
bool same_replay_state(const Snapshot& a, const Snapshot& b);

class SnapshotRing {
 public:
  static constexpr std::size_t kDefaultBudgetBytes = std::size_t{64} << 20;
  // interval_s: a snapshot is kept when it is at least this much simulated time after the last
  // one kept (the UI sees snapshots at its frame rate, whatever the simulation's speed).
  explicit SnapshotRing(std::size_t budget_bytes = kDefaultBudgetBytes, double interval_s = 0.005);

  // Keeps a copy of s (without curve and cycles) when it is due; a snapshot of a new run, or
  // one earlier than the newest kept (a reset), clears the ring first. True when kept.
  bool record(const Snapshot& s, std::uint64_t run_id);
  void clear();

  std::size_t size() const { return frames_.size(); }
  bool empty() const { return frames_.empty(); }
  const Snapshot& at(std::size_t i) const { return frames_[i]; }  // 0: the oldest
  std::size_t bytes() const { return bytes_; }
  std::size_t budget_bytes() const { return budget_bytes_; }
  double oldest_t_s() const { return frames_.empty() ? 0 : frames_.front().t_s; }
  double newest_t_s() const { return frames_.empty() ? 0 : frames_.back().t_s; }
  // The index of the kept snapshot nearest to time t_s (size() must be > 0).
  std::size_t index_near(double t_s) const;

 private:
  std::size_t budget_bytes_;
  double interval_s_;
  std::deque<Snapshot> frames_;
  std::deque<std::size_t> frame_bytes_;
  std::size_t bytes_ = 0;
  std::uint64_t run_id_ = 0;
};

}  // namespace sievelab
