#include "core/sim/bed.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/util/rng.hpp"

namespace sievelab {

namespace {

class Grid {  // hash grid of placed particles for the overlap test
 public:
  explicit Grid(double cell) : cell_(cell) {}
  bool free(const std::vector<BedParticle>& placed, double x, double y, double z, double d) const {
    const long c[3] = {key1(x), key1(y), key1(z)};
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (int k : it->second) {
            const BedParticle& q = placed[k];
            const double rx = q.x_m - x, ry = q.y_m - y, rz = q.z_m - z;
            const double reach = 0.5 * (q.diameter_m + d) * 1.0001;  // strictly not touching
            if (rx * rx + ry * ry + rz * rz < reach * reach) return false;
          }
        }
    return true;
  }
  void add(const BedParticle& b, int index) { cells_[key(key1(b.x_m), key1(b.y_m), key1(b.z_m))].push_back(index); }

 private:
  long key1(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long key(long a, long b, long c) { return (a * 73856093L) ^ (b * 19349663L) ^ (c * 83492791L); }
  double cell_;
  std::unordered_map<long, std::vector<int>> cells_;
};

}  // namespace

BedCounts bed_counts(const ParticlesSection& spec) {
  if (!(spec.bed_volume_m3 > 0)) return {spec.small_count, spec.large_count};
  const auto sphere_m3 = [](double d) { return M_PI / 6 * d * d * d; };
  const double given_m3 = spec.small_count * sphere_m3(spec.small_diameter_m) +
                          spec.large_count * sphere_m3(spec.large_diameter_m);
  if (!(given_m3 > 0)) return {spec.small_count, spec.large_count};
  const double f = spec.bed_volume_m3 / given_m3;
  return {static_cast<int>(std::lround(f * spec.small_count)), static_cast<int>(std::lround(f * spec.large_count))};
}

std::vector<BedParticle> generate_bed(const ParticlesSection& spec, double region_radius_m, double base_z_m,
                                      const std::function<void(const BedProgress&)>& on_progress) {
  Rng rng(spec.seed);
  struct Item { double d; SizeClass c; };
  const BedCounts counts = bed_counts(spec);
  std::vector<Item> small(counts.small, {spec.small_diameter_m, SizeClass::small});
  std::vector<Item> large(counts.large, {spec.large_diameter_m, SizeClass::large});
  // the order of insertion; each group gets its own band of the column
  std::vector<std::vector<Item>> groups;
  if (spec.arrangement == Arrangement::small_bottom) groups = {small, large};
  else if (spec.arrangement == Arrangement::small_top) groups = {large, small};
  else {
    std::vector<Item> all = small;
    all.insert(all.end(), large.begin(), large.end());
    for (std::size_t i = all.size(); i > 1; --i) std::swap(all[i - 1], all[rng.below(i)]);  // Fisher-Yates
    groups = {all};
  }
  const double d_max = std::max(spec.small_diameter_m, spec.large_diameter_m);
  Grid grid(d_max);
  std::vector<BedParticle> placed;
  const std::size_t total = small.size() + large.size();
  placed.reserve(total);
  double band_lo = base_z_m;
  for (const auto& group : groups) {
    double volume = 0;
    for (const Item& it : group) volume += M_PI / 6 * it.d * it.d * it.d;
    const double area = M_PI * region_radius_m * region_radius_m;
    double band_hi = band_lo + std::max(volume / (kLoosePacking * area), d_max * 1.5);
    for (const Item& it : group) {
      const double r = 0.5 * it.d;
      const double reach = region_radius_m - r;
      for (int attempt = 0;; ++attempt) {
        if (attempt > 0 && attempt % 2000 == 0) band_hi += d_max;  // too crowded: grow the band
        const double x = rng.uniform(-reach, reach), y = rng.uniform(-reach, reach);
        if (x * x + y * y > reach * reach) continue;
        const double z = rng.uniform(band_lo + r, std::max(band_lo + r, band_hi - r));
        if (!grid.free(placed, x, y, z, it.d)) continue;
        placed.push_back({x, y, z, it.d, it.c});
        grid.add(placed.back(), static_cast<int>(placed.size()) - 1);
        if (on_progress && placed.size() % kBedProgressEvery == 0) on_progress({placed.size(), total});
        break;
      }
    }
    band_lo = band_hi;
  }
  if (on_progress) on_progress({placed.size(), placed.size()});
  return placed;
}

}  // namespace sievelab
