// SpacedArray<T>: a std::vector whose storage lies on pages of its own, with at least one free
// page after its end, and starts at a different offset into its first page than the arrays
// allocated just before it.
//
// Why: the step splits every particle array into blocks and two cores update neighbouring
// blocks at once. Arrays allocated back to back put one core's part of an array right against
// the other core's part of the next, and a core's hardware prefetchers run past the lines it
// touches into lines the other core then writes: each such line moves between the cores every
// pass (bench/README.md, "Latest figures"; sievelab_split_probe measures it). With a free
// page between arrays, the 844-sphere floor bed on two threads stepped 11-13 % faster and the
// woven bed 13 % (one thread: the same). The stagger matters too: arrays that all start at
// the same offset into a page alias in the L1 cache and the store buffer (4 KiB aliasing),
// which made one thread 6 % slower in a trial with page-aligned starts.
//
// Only where the memory lies changes: results are the same bits.
#pragma once
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <vector>

namespace sievelab {

inline constexpr std::size_t kPageBytes = 4096;

template <class T>
struct SpacedAllocator {
  using value_type = T;
  // 31 offsets, 128 bytes apart: consecutive arrays fall in different cache sets
  static constexpr std::size_t kStaggerBytes = 128, kStaggers = 31;
  // Arrays up to this size are spaced. Beyond it a block's part of an array is so much longer
  // than the prefetchers' reach that the spill costs little, and the free pages would add to
  // the peak memory (the 84,400-sphere bench: 0.977 KiB per particle plain, 0.999 spaced).
  static constexpr std::size_t kLargestSpacedBytes = 128 * 1024;
  static bool spaced(std::size_t n) { return n * sizeof(T) <= kLargestSpacedBytes; }
  // the stagger (under a page), the data and at least one free page after it, in whole pages
  static std::size_t block_bytes(std::size_t n) { return (n * sizeof(T) + 2 * kPageBytes - 1) / kPageBytes * kPageBytes; }

  SpacedAllocator() noexcept = default;
  template <class U>
  SpacedAllocator(const SpacedAllocator<U>&) noexcept {}

  T* allocate(std::size_t n) {
    if (n > (static_cast<std::size_t>(-1) - 2 * kPageBytes) / sizeof(T)) throw std::bad_array_new_length();
    if (!spaced(n)) {
      if (void* p = std::malloc(n * sizeof(T))) return static_cast<T*>(p);
      throw std::bad_alloc();
    }
    void* p = std::aligned_alloc(kPageBytes, block_bytes(n));
    if (!p) throw std::bad_alloc();
    static std::atomic<unsigned> count{0};
    const std::size_t stagger = count.fetch_add(1, std::memory_order_relaxed) % kStaggers * kStaggerBytes;
    return reinterpret_cast<T*>(static_cast<char*>(p) + stagger);
  }
  void deallocate(T* p, std::size_t n) noexcept {
    // a spaced block starts at the page the data starts in (the stagger is under a page)
    if (spaced(n)) std::free(reinterpret_cast<void*>(reinterpret_cast<std::uintptr_t>(p) & ~std::uintptr_t{kPageBytes - 1}));
    else std::free(p);
  }

  template <class U>
  bool operator==(const SpacedAllocator<U>&) const noexcept { return true; }
};

template <class T>
using SpacedArray = std::vector<T, SpacedAllocator<T>>;

}  // namespace sievelab
