#include "core/neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/util/cpu_clones.hpp"

namespace sievelab {

int block_count(std::size_t n) {
  const std::size_t extra = n / 16384;
  return static_cast<int>(std::min<std::size_t>(2 + 2 * extra, kMaxBlocks));
}

namespace {

constexpr std::uint32_t kGone = ~std::uint32_t{0};

// The cell grid of one build: cells no smaller than the largest reach, x slowest and z fastest,
// so that contiguous index ranges are slabs across the column (see the blocks).
struct CellGrid {
  double lo[3] = {1e300, 1e300, 1e300};
  double cell = 0;
  long dims[3] = {1, 1, 1};
  long cell_of(const Particles& p, std::size_t i, long (&c)[3]) const {
    const double q[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d) c[d] = std::clamp(static_cast<long>((q[d] - lo[d]) / cell), 0L, dims[d] - 1);
    return (c[0] * dims[1] + c[1]) * dims[2] + c[2];
  }
  std::size_t cells() const { return static_cast<std::size_t>(dims[0] * dims[1] * dims[2]); }
};

// 1. remember the history of the pairs in contact, by their particles
// (counted first: the held pairs are the largest scratch of a rebuild, no growth slack)
void hold_histories(VerletList& list) {
  VerletList::Scratch& sc = list.scratch;
  std::size_t held = 0;
  for (std::size_t k = 0; k < list.owner.size(); ++k) {
    const double* s = &list.xi[3 * k];
    held += s[0] != 0 || s[1] != 0 || s[2] != 0;
  }
  sc.old.clear();
  sc.old.reserve(held);
  for (std::size_t k = 0; k < list.owner.size(); ++k) {
    const double* s = &list.xi[3 * k];
    if (s[0] != 0 || s[1] != 0 || s[2] != 0) sc.old.push_back({list.owner[k], list.partner[k], {s[0], s[1], s[2]}});
  }
}

// The grid over the living particles (into sc.living); grown if a stray particle would make
// it huge.
CellGrid grid_of_living(VerletList& list, const Particles& p, const std::vector<std::uint8_t>& alive) {
  VerletList::Scratch& sc = list.scratch;
  CellGrid g;
  double rmax = 0;
  double hi[3] = {-1e300, -1e300, -1e300};
  sc.living.clear();
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!alive[i]) continue;
    sc.living.push_back(static_cast<std::uint32_t>(i));
    rmax = std::max(rmax, p.radius[i]);
    const double c[3] = {p.x[i], p.y[i], p.z[i]};
    for (int d = 0; d < 3; ++d) { g.lo[d] = std::min(g.lo[d], c[d]); hi[d] = std::max(hi[d], c[d]); }
  }
  g.cell = std::max(2 * rmax + list.skin_m, 1e-9);
  const double max_cells = 8.0 * static_cast<double>(sc.living.size()) + 64.0;
  for (;;) {
    double total = 1;
    if (!sc.living.empty())
      for (int d = 0; d < 3; ++d) {
        g.dims[d] = static_cast<long>((hi[d] - g.lo[d]) / g.cell) + 1;
        total *= static_cast<double>(g.dims[d]);
      }
    if (total <= max_cells) break;
    g.cell *= 1.25;
  }
  return g;
}

// 2. sort the living particles by cell (sc.cell_start: each cell's first particle after the
// sort; sc.renumber: the new index of each old one)
void sort_by_cell(VerletList& list, Particles& p, std::vector<std::uint8_t>& alive, const CellGrid& g) {
  VerletList::Scratch& sc = list.scratch;
  const std::vector<std::uint32_t>& living = sc.living;
  const std::size_t n_all = p.size();
  sc.cell_start.assign(g.cells() + 1, 0);
  sc.cell_index.resize(living.size());
  for (std::size_t k = 0; k < living.size(); ++k) {
    long c[3];
    sc.cell_index[k] = static_cast<std::uint32_t>(g.cell_of(p, living[k], c));
    ++sc.cell_start[sc.cell_index[k] + 1];
  }
  std::partial_sum(sc.cell_start.begin(), sc.cell_start.end(), sc.cell_start.begin());
  sc.order.resize(living.size());
  sc.fill.assign(sc.cell_start.begin(), sc.cell_start.end() - 1);
  for (std::size_t k = 0; k < living.size(); ++k) sc.order[sc.fill[sc.cell_index[k]]++] = living[k];
  sc.renumber.assign(n_all, kGone);
  for (std::size_t k = 0; k < sc.order.size(); ++k) sc.renumber[sc.order[k]] = static_cast<std::uint32_t>(k);
  p.reorder(sc.order);
  alive.assign(p.size(), 1);
}

// 3. pairs i < j within r_i + r_j + skin, scanning the cells around i's; the cells are
// visited in increasing index order, so each owner's partners come out sorted. Particles are
// sorted by cell, so a partner j > i lies in i's cell or a later one: the 13 neighbour cells
// that come earlier (lexicographically lower offsets) are skipped.
void find_pairs(VerletList& list, const Particles& p, const CellGrid& g) {
  const VerletList::Scratch& sc = list.scratch;
  const std::size_t n = p.size();
  list.offset.assign(n + 1, 0);
  // room for the last build's pairs and an eighth more: a list that grows a little reallocates
  // once to a little more, not to twice its size
  const std::size_t room = list.owner.size() + list.owner.size() / 8 + 64;
  list.owner.clear();
  list.partner.clear();
  list.owner.reserve(room);
  list.partner.reserve(room);
  // The cells z-1, z, z+1 of one (x, y) column are consecutive (z fastest), and so are their
  // particles: each of the 5 columns (dx, dy) = (0, 0), (0, 1), (1, -1), (1, 0), (1, 1) is one
  // index range (from i's own cell up in its own column), visited in the same order as cell by cell.
  constexpr long kColumns[5][2] = {{0, 0}, {0, 1}, {1, -1}, {1, 0}, {1, 1}};
  const long* dims = g.dims;
  // raw pointers, and each particle's partners gathered without a branch into `near` before
  // they are appended: with push_back in the loop the compiler reloads every array's address
  // for every candidate (the test and the order are the same)
  const double *__restrict x = p.x.data(), *__restrict y = p.y.data(), *__restrict z = p.z.data();
  const double* __restrict radius = p.radius.data();
  const double skin = list.skin_m;
  const std::uint32_t* __restrict cell_start = sc.cell_start.data();
  std::vector<std::uint32_t>& near_list = list.scratch.near;
  if (near_list.size() < n + 1) near_list.resize(n + 1);
  std::uint32_t* __restrict near = near_list.data();
  for (std::size_t i = 0; i < n; ++i) {
    long c[3];
    g.cell_of(p, i, c);
    const double xi = x[i], yi = y[i], zi = z[i], ri = radius[i];
    std::size_t found = 0;
    for (const auto& d : kColumns) {
      const long cx = c[0] + d[0], cy = c[1] + d[1];
      if (cy < 0 || cx >= dims[0] || cy >= dims[1]) continue;
      const long z_lo = d[0] == 0 && d[1] == 0 ? c[2] : std::max(c[2] - 1, 0L), z_hi = std::min(c[2] + 1, dims[2] - 1);
      const std::size_t column = static_cast<std::size_t>((cx * dims[1] + cy) * dims[2]);
      const std::uint32_t last = cell_start[column + z_hi + 1];
      for (std::uint32_t j = std::max<std::uint32_t>(cell_start[column + z_lo], static_cast<std::uint32_t>(i + 1));
           j < last; ++j) {
        const double rx = x[j] - xi, ry = y[j] - yi, rz = z[j] - zi;
        const double reach = ri + radius[j] + skin;
        near[found] = j;
        found += rx * rx + ry * ry + rz * rz < reach * reach;
      }
    }
    list.partner.insert(list.partner.end(), near, near + found);
    list.owner.insert(list.owner.end(), found, static_cast<std::uint32_t>(i));
    list.offset[i + 1] = static_cast<std::uint32_t>(list.owner.size());
    // (a clamped stray particle can break the visiting order: sort to be sure)
    if (!std::is_sorted(list.partner.begin() + list.offset[i], list.partner.end()))
      std::sort(list.partner.begin() + list.offset[i], list.partner.end());
  }
}

// 4. blocks, cross pairs and the slots their results go through
void cut_blocks(VerletList& list, std::size_t n) {
  const int blocks = block_count(n);
  list.block_start.resize(static_cast<std::size_t>(blocks) + 1);
  const bool shared = list.block_share.size() == static_cast<std::size_t>(blocks);
  double before = 0;  // the shares of the blocks before b
  for (int b = 0; b <= blocks; ++b) {
    if (list.one_block) {
      list.block_start[b] = b == 0 ? 0 : static_cast<std::uint32_t>(n);
    } else if (!shared || b == 0 || b == blocks) {
      list.block_start[b] = static_cast<std::uint32_t>(n * static_cast<std::size_t>(b) / static_cast<std::size_t>(blocks));
    } else {
      before += list.block_share[b - 1];
      const double at = std::clamp(std::round(before * static_cast<double>(n)), 0.0, static_cast<double>(n));
      list.block_start[b] = std::max(list.block_start[b - 1], static_cast<std::uint32_t>(at));
    }
  }
  list.cross_begin.resize(n);
  list.cross_slot.resize(n);
  list.cross_pair.clear();
  list.cross_in_offset.assign(n + 1, 0);
  for (int b = 0; b < blocks; ++b) {
    const std::uint32_t end = list.block_start[b + 1];
    for (std::uint32_t i = list.block_start[b]; i < end; ++i) {
      const auto first = list.partner.begin() + list.offset[i], last = list.partner.begin() + list.offset[i + 1];
      const auto cut = std::lower_bound(first, last, end);
      list.cross_begin[i] = static_cast<std::uint32_t>(cut - list.partner.begin());
      list.cross_slot[i] = static_cast<std::uint32_t>(list.cross_pair.size());
      for (std::uint32_t k = list.cross_begin[i]; k < list.offset[i + 1]; ++k) {
        list.cross_pair.push_back(k);
        ++list.cross_in_offset[list.partner[k] + 1];
      }
    }
  }
  std::partial_sum(list.cross_in_offset.begin(), list.cross_in_offset.end(), list.cross_in_offset.begin());
  list.cross_in.resize(list.cross_pair.size());
  std::vector<std::uint32_t>& fill = list.scratch.fill;
  fill.assign(list.cross_in_offset.begin(), list.cross_in_offset.end() - 1);
  for (std::size_t s = 0; s < list.cross_pair.size(); ++s)  // slots are in owner order: stable
    list.cross_in[fill[list.partner[list.cross_pair[s]]]++] = static_cast<std::uint32_t>(s);
}

// 5. carry the history over: the same two particles under their new numbers
void carry_histories(VerletList& list) {
  const VerletList::Scratch& sc = list.scratch;
  const std::size_t np = list.owner.size();
  list.xi.assign(3 * np, 0.0);
  list.touching.assign(np, 0);
  for (const VerletList::Scratch::Held& h : sc.old) {
    // the pair, if still in the list, is in the smaller one's row, whose partners are sorted
    std::uint32_t a = sc.renumber[h.owner], b = sc.renumber[h.partner];
    if (a == kGone || b == kGone) continue;
    if (a > b) std::swap(a, b);
    const auto first = list.partner.begin() + list.offset[a], last = list.partner.begin() + list.offset[a + 1];
    const auto it = std::lower_bound(first, last, b);
    if (it == last || *it != b) continue;
    const std::size_t k = static_cast<std::size_t>(it - list.partner.begin());
    for (int d = 0; d < 3; ++d) list.xi[3 * k + d] = h.xi[d];
    list.touching[k] = 1;
  }
}

}  // namespace

void recut_blocks(VerletList& list, std::size_t n) {
  if (list.offset.size() != n + 1) return;  // no list yet: the first build cuts it
  cut_blocks(list, n);
}

SIEVELAB_CPU_CLONES void build_verlet_list(VerletList& list, Particles& p, std::vector<std::uint8_t>& alive) {
  hold_histories(list);
  const CellGrid grid = grid_of_living(list, p, alive);
  sort_by_cell(list, p, alive, grid);
  find_pairs(list, p, grid);
  cut_blocks(list, p.size());
  carry_histories(list);
  for (std::size_t i = 0; i < p.size(); ++i) { p.x0[i] = p.x[i]; p.y0[i] = p.y[i]; p.z0[i] = p.z[i]; }
  ++list.builds;
}

}  // namespace sievelab
