#include "app/gui/snapshot_ring.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sievelab {
namespace {

template <class T>
std::size_t vector_bytes(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

bool same_aperture(const ApertureState& a, const ApertureState& b) {
  return a.index.i == b.index.i && a.index.j == b.index.j && a.centre_x_m == b.centre_x_m &&
         a.centre_y_m == b.centre_y_m && a.blocked == b.blocked && a.particle_id == b.particle_id &&
         a.blocked_since_s == b.blocked_since_s && a.dwell_s == b.dwell_s && a.longest_dwell_s == b.longest_dwell_s &&
         a.distinct_plugs == b.distinct_plugs;
}

}  // namespace

std::size_t snapshot_bytes(const Snapshot& s) {
  return sizeof(Snapshot) + vector_bytes(s.x_m) + vector_bytes(s.y_m) + vector_bytes(s.z_m) + vector_bytes(s.radius_m) +
         vector_bytes(s.speed_mps) + vector_bytes(s.size_class) + vector_bytes(s.id) + vector_bytes(s.apertures) +
         vector_bytes(s.curve) + vector_bytes(s.cycles);
}

bool same_replay_state(const Snapshot& a, const Snapshot& b) {
  if (a.step != b.step || a.t_s != b.t_s || a.mesh_z_m != b.mesh_z_m || a.column_enabled != b.column_enabled ||
      a.column_diameter_m != b.column_diameter_m || a.column_height_m != b.column_height_m)
    return false;
  if (!same_bits(a.x_m, b.x_m) || !same_bits(a.y_m, b.y_m) || !same_bits(a.z_m, b.z_m) ||
      !same_bits(a.radius_m, b.radius_m) || !same_bits(a.speed_mps, b.speed_mps) ||
      !same_bits(a.size_class, b.size_class) || !same_bits(a.id, b.id))
    return false;
  if (a.mesh.kind != b.mesh.kind || a.mesh.pitch_m != b.mesh.pitch_m || a.mesh.aperture_m != b.mesh.aperture_m) return false;
  if (a.apertures.size() != b.apertures.size()) return false;
  for (std::size_t k = 0; k < a.apertures.size(); ++k)
    if (!same_aperture(a.apertures[k], b.apertures[k])) return false;
  return a.latest.t_s == b.latest.t_s && a.latest.blocked_apertures == b.latest.blocked_apertures &&
         a.latest.particles_left == b.latest.particles_left && a.latest.residue == b.latest.residue;
}

SnapshotRing::SnapshotRing(std::size_t budget_bytes, double interval_s)
    : budget_bytes_(budget_bytes), interval_s_(interval_s) {}

void SnapshotRing::clear() {
  frames_.clear();
  frame_bytes_.clear();
  bytes_ = 0;
}

bool SnapshotRing::record(const Snapshot& s, std::uint64_t run_id) {
  if (run_id != run_id_ || (!frames_.empty() && s.t_s < frames_.back().t_s)) {
    clear();
    run_id_ = run_id;
  }
  if (!frames_.empty() && s.t_s < frames_.back().t_s + interval_s_) return false;
  Snapshot kept;
  kept.step = s.step;
  kept.t_s = s.t_s;
  kept.x_m = s.x_m;
  kept.y_m = s.y_m;
  kept.z_m = s.z_m;
  kept.radius_m = s.radius_m;
  kept.speed_mps = s.speed_mps;
  kept.size_class = s.size_class;
  kept.id = s.id;
  kept.mesh = s.mesh;
  kept.mesh_z_m = s.mesh_z_m;
  kept.column_enabled = s.column_enabled;
  kept.column_diameter_m = s.column_diameter_m;
  kept.column_height_m = s.column_height_m;
  kept.apertures = s.apertures;
  kept.latest = s.latest;
  const std::size_t size = snapshot_bytes(kept);
  if (size > budget_bytes_) return false;
  while (!frames_.empty() && bytes_ + size > budget_bytes_) {
    bytes_ -= frame_bytes_.front();
    frames_.pop_front();
    frame_bytes_.pop_front();
  }
  frames_.push_back(std::move(kept));
  frame_bytes_.push_back(size);
  bytes_ += size;
  return true;
}

std::size_t SnapshotRing::index_near(double t_s) const {
  const auto later = std::lower_bound(frames_.begin(), frames_.end(), t_s,
                                      [](const Snapshot& f, double t) { return f.t_s < t; });
  std::size_t k = static_cast<std::size_t>(later - frames_.begin());
  if (k >= frames_.size()) return frames_.size() - 1;
  if (k > 0 && t_s - frames_[k - 1].t_s < frames_[k].t_s - t_s) --k;
  return k;
}

}  // namespace sievelab
