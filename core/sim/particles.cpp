#include "core/sim/particles.hpp"

#include <algorithm>

namespace sievelab {

namespace {
// v[k] = old v[perm[k]] for every k in [0, n), items of `stride` elements, in place: cycle by
// cycle, done marking the items already written.
template <class Array>
void permute_in_place(Array& v, const std::vector<std::uint32_t>& perm, std::vector<std::uint8_t>& done,
                      std::size_t stride) {
  const std::size_t n = perm.size();
  std::fill(done.begin(), done.end(), 0);
  typename Array::value_type held[kWallSlots];
  for (std::size_t start = 0; start < n; ++start) {
    if (done[start] || perm[start] == start) continue;
    std::copy_n(&v[start * stride], stride, held);
    std::size_t k = start;
    for (;;) {
      done[k] = 1;
      const std::size_t src = perm[k];
      if (src == start) { std::copy_n(held, stride, &v[k * stride]); break; }
      std::copy_n(&v[src * stride], stride, &v[k * stride]);
      k = src;
    }
  }
}
}  // namespace

void Particles::resize(std::size_t n) {
  for (SpacedArray<double>* v : real_arrays(*this)) v->resize(n, 0.0);
  id.resize(n, 0);
  size_class.resize(n, SizeClass::small);
  wall.resize(n * kWallSlots);
  wall_live.resize(n, 0);
}

void Particles::reorder(const std::vector<std::uint32_t>& order) {
  // The arrays of doubles by a gather into one spare array, swapped in (a straight pass, faster
  // than following cycles: 2 % of the floor bench's step); the rest in place, with no second copy (the wall
  // history is the largest): order extended to a permutation of all n (the dropped particles
  // last), applied cycle by cycle, then every array cut to the kept ones.
  const std::size_t n = size(), m = order.size();
  if (wall_live.size() != n) wall_live.assign(n, static_cast<std::uint8_t>(kWallSlots));  // unknown: all slots
  std::vector<std::uint32_t>& perm = spare.perm;
  std::vector<std::uint8_t>& done = spare.done;
  done.assign(n, 0);
  perm.assign(order.begin(), order.end());
  for (std::uint32_t src : order) done[src] = 1;
  for (std::size_t k = 0; k < n; ++k)
    if (!done[k]) perm.push_back(static_cast<std::uint32_t>(k));
  SpacedArray<double>& gathered = spare.gathered;
  for (SpacedArray<double>* v : real_arrays(*this)) {
    gathered.resize(m);
    const double* __restrict from = v->data();
    double* __restrict to = gathered.data();
    for (std::size_t k = 0; k < m; ++k) to[k] = from[order[k]];
    v->swap(gathered);
  }
  permute_in_place(id, perm, done, 1);
  id.resize(m);
  permute_in_place(size_class, perm, done, 1);
  size_class.resize(m);
  permute_in_place(wall_live, perm, done, 1);
  wall_live.resize(m);
  permute_in_place(wall, perm, done, kWallSlots);
  wall.resize(m * kWallSlots);
}

}  // namespace sievelab
