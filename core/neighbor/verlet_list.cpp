#include "core/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sievelab {

namespace {
inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
}  // namespace

void build_verlet_list(VerletList& list, Particles& p, std::vector<std::uint8_t>& alive) {
  // 1. remember the history of the pairs in contact, by id
  std::vector<std::pair<std::uint64_t, std::uint32_t>> old;  // (key, old pair index)
  for (std::size_t k = 0; k < list.owner.size(); ++k) {
    const double* s = &list.xi[3 * k];
    if (s[0] != 0 || s[1] != 0 || s[2] != 0)
      old.emplace_back(pair_key(p.id[list.owner[k]], p.id[list.partner[k]]), static_cast<std::uint32_t>(k));
  }
  std::sort(old.begin(), old.end());
  std::vector<double> old_xi(3 * old.size());
  for (std::size_t m = 0; m < old.size(); ++m)
    for (int c = 0; c < 3; ++c) old_xi[3 * m + c] = list.xi[3 * old[m].second + c];

  // 2. sort the living particles by cell
  const std::size_t n_all = p.size();
  double rmax = 0;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  std::vector<std::uint32_t> living;
  living.reserve(n_all);
  for (std::size_t i = 0; i < n_all; ++i) {
    if (!alive[i]) continue;
    living.push_back(static_cast<std::uint32_t>(i));
    rmax = std::max(rmax, p.radius[i]);
    const double c[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d) { lo[d] = std::min(lo[d], c[d]); hi[d] = std::max(hi[d], c[d]); }
  }
  // cells no smaller than the largest reach; grown if a stray particle would make the grid huge
  double cell = std::max(2 * rmax + list.skin_m, 1e-9);
  long dims[3] = {1, 1, 1};
  const double max_cells = 8.0 * static_cast<double>(living.size()) + 64.0;
  for (;;) {
    double total = 1;
    if (!living.empty())
      for (int d = 0; d < 3; ++d) {
        dims[d] = static_cast<long>((hi[d] - lo[d]) / cell) + 1;
        total *= static_cast<double>(dims[d]);
      }
    if (total <= max_cells) break;
    cell *= 1.25;
  }
  auto cell_of = [&](std::size_t i, long (&c)[3]) {
    const double q[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<long>((q[d] - lo[d]) / cell), 0L, dims[d] - 1);
    return (c[2] * dims[1] + c[1]) * dims[0] + c[0];
  };
  const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
  std::vector<std::uint32_t> cell_start(cells + 1, 0);
  std::vector<std::uint32_t> cell_index(living.size());
  for (std::size_t k = 0; k < living.size(); ++k) {
    long c[3];
    cell_index[k] = static_cast<std::uint32_t>(cell_of(living[k], c));
    ++cell_start[cell_index[k] + 1];
  }
  std::partial_sum(cell_start.begin(), cell_start.end(), cell_start.begin());
  std::vector<std::uint32_t> order(living.size());
  {
    std::vector<std::uint32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (std::size_t k = 0; k < living.size(); ++k) order[fill[cell_index[k]]++] = living[k];
  }
  p.reorder(order);
  alive.assign(p.size(), 1);
  const std::size_t n = p.size();

  // 3. pairs i < j within r_i + r_j + skin, scanning the 27 cells around i's
  list.offset.assign(n + 1, 0);
  list.owner.clear();
  list.partner.clear();
  for (std::size_t i = 0; i < n; ++i) {
    long c[3];
    cell_of(i, c);
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx) {
          const long cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
          if (cx < 0 || cy < 0 || cz < 0 || cx >= dims[0] || cy >= dims[1] || cz >= dims[2]) continue;
          const std::size_t cc = static_cast<std::size_t>((cz * dims[1] + cy) * dims[0] + cx);
          for (std::uint32_t j = cell_start[cc]; j < cell_start[cc + 1]; ++j) {
            if (j <= i) continue;
            const double rx = p.x[j] - p.x[i], ry = p.y[j] - p.y[i], rz = p.z[j] - p.z[i];
            const double reach = p.radius[i] + p.radius[j] + list.skin_m;
            if (rx * rx + ry * ry + rz * rz < reach * reach) {
              list.owner.push_back(static_cast<std::uint32_t>(i));
              list.partner.push_back(j);
            }
          }
        }
    list.offset[i + 1] = static_cast<std::uint32_t>(list.owner.size());
  }
  // partners of each owner in increasing order: the pair order is then fixed by the state alone
  for (std::size_t i = 0; i < n; ++i)
    std::sort(list.partner.begin() + list.offset[i], list.partner.begin() + list.offset[i + 1]);

  // 4. carry the history over
  const std::size_t np = list.owner.size();
  list.xi.assign(3 * np, 0.0);
  if (!old.empty()) {
    for (std::size_t k = 0; k < np; ++k) {
      const std::uint64_t key = pair_key(p.id[list.owner[k]], p.id[list.partner[k]]);
      auto it = std::lower_bound(old.begin(), old.end(), std::make_pair(key, 0u));
      if (it != old.end() && it->first == key) {
        const std::size_t m = static_cast<std::size_t>(it - old.begin());
        for (int d = 0; d < 3; ++d) list.xi[3 * k + d] = old_xi[3 * m + d];
      }
    }
  }

  // 5. incidence lists for the deterministic gather
  list.inc_offset.assign(n + 1, 0);
  for (std::size_t k = 0; k < np; ++k) {
    ++list.inc_offset[list.owner[k] + 1];
    ++list.inc_offset[list.partner[k] + 1];
  }
  std::partial_sum(list.inc_offset.begin(), list.inc_offset.end(), list.inc_offset.begin());
  list.inc_pair.resize(2 * np);
  {
    std::vector<std::uint32_t> fill(list.inc_offset.begin(), list.inc_offset.end() - 1);
    for (std::size_t k = 0; k < np; ++k) {
      list.inc_pair[fill[list.owner[k]]++] = static_cast<std::uint32_t>(k);
      list.inc_pair[fill[list.partner[k]]++] = static_cast<std::uint32_t>(k) | kPartnerBit;
    }
  }
  for (std::size_t i = 0; i < n; ++i) { p.x0[i] = p.x[i]; p.y0[i] = p.y[i]; p.z0[i] = p.z[i]; }
  ++list.builds;
}

}  // namespace sievelab
