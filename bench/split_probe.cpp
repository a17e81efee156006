// sievelab_split_probe: what two cores pay for sharing contiguous arrays, without the simulator.
//
// Two threads each update their own part of 15 arrays of N doubles (a kick-and-drift loop like
// the step's pass A), and meet at a spin barrier after every pass, as the step's blocks do. The
// only difference between the layouts is where the two parts lie in memory:
//   halves    one allocation per array; thread 0 takes [0, N/2), thread 1 [N/2, N): the step's
//             layout (its blocks are contiguous index ranges of every particle array)
//   gapped    the same, with G unused doubles between the halves and after each array's end
//   separate  each thread its own allocations (which the heap puts side by side)
//   spaced    the halves, each array a SpacedArray (core/util/spaced_array.hpp: pages of its
//             own, a free page after it, its start staggered), walked upwards by both threads
//   spaced, thread 0 downwards   the step's layout since 13 December 2026: thread 0 walks its
//             half from the middle down, away from thread 1's (as the step's order-free loops do)
//   cut on a page boundary   contiguous, each array placed so that thread 1's half starts a page
//             (whether the prefetchers stop at a page: they do not, and every array then starts
//             at the same offset into a page)
//   cut near a page boundary   the same, thread 1's half starting 64 k bytes before a page's end
//             for array k (k mod 8)
// and, as the yardstick, one thread updating its half alone. It prints microseconds per pass
// per thread (median over --reps runs of the mean over the passes). On the project's VM (2 vCPUs
// of an AMD EPYC, Zen 5), N = 844: alone 1.64 us, halves 2.93 / 2.82, separate 2.84 / 2.72,
// gapped 2.06 with G = 64 (512 B), 1.65 / 1.80 with 256, 1.68 / 1.54 with 512 (4 KiB): the
// cores' hardware prefetchers run kilobytes past what a thread touches, into the other core's
// part, and each such line then has to move back. At N = 8,440 the same costs 10-20 %. Later
// (13 December, 03:20 UTC): alone 1.52, halves 2.54 / 2.43, spaced 1.72 / 2.30, spaced with
// thread 0 downwards 1.93 / 1.88. On 25 December (13:50 UTC): alone 1.51, halves 2.42 / 2.42,
// gapped 1.58 / 1.55, spaced 1.75 / 2.32, spaced with thread 0 downwards 1.85 / 1.82, cut on a
// page boundary 2.33 / 3.04, near one 1.69 / 2.38: only free memory between the parts helps.
// First it times a cache line's round trip between the two threads (--line-only: that alone).
//   sievelab_split_probe [--n 844] [--gap 512] [--passes 200000] [--reps 3] [--line-only]
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "core/util/spaced_array.hpp"

namespace {

constexpr int kArrays = 15;
using Clock = std::chrono::steady_clock;

// the update of element i of the arrays a[0..14]: three kicks, three drifts; returns the squared
// displacement (whose largest value is returned by pass, so that nothing is optimised away)
inline double update(double* const* a, std::size_t i) {
  a[3][i] += 0.5e-5 * a[0][i] * a[6][i];
  a[4][i] += 0.5e-5 * a[1][i] * a[6][i];
  a[5][i] += 0.5e-5 * a[2][i] * a[6][i];
  a[7][i] += 1e-5 * a[3][i];
  a[8][i] += 1e-5 * a[4][i];
  a[9][i] += 1e-5 * a[5][i];
  const double dx = a[7][i] - a[10][i], dy = a[8][i] - a[11][i], dz = a[9][i] - a[12][i];
  return dx * dx + dy * dy + dz * dz;
}
// one part [begin, end), upwards or from end - 1 down
double pass(double* const* a, std::size_t begin, std::size_t end, bool down) {
  double largest = 0;
  if (down)
    for (std::size_t i = end; i-- > begin;) largest = std::max(largest, update(a, i));
  else
    for (std::size_t i = begin; i < end; ++i) largest = std::max(largest, update(a, i));
  return largest;
}

struct Part {
  double* a[kArrays];
  std::size_t begin, end;
  bool down = false;  // walk the part from its end down
};

// Allocates the arrays of one layout; returns each thread's part.
std::vector<Part> layout(const std::string& kind, std::size_t n, std::size_t gap, std::vector<std::vector<double>>& store,
                         std::vector<sievelab::SpacedArray<double>>& spaced) {
  std::vector<Part> parts(2);
  const std::size_t half = n / 2;
  if (kind == "page_cut" || kind == "page_cut_staggered") {
    // one contiguous array each, placed so that element `half` starts a page (staggered: lies
    // 64 k bytes before a page's end for array k, k < 8)
    store.reserve(kArrays);
    for (int k = 0; k < kArrays; ++k) {
      store.emplace_back(n + 3 * 512, 1e-3 * k);
      const auto base = reinterpret_cast<std::uintptr_t>(store.back().data());
      const std::uintptr_t cut_at = (base + half * 8 + 4095) / 4096 * 4096 + 4096 -
                                    (kind == "page_cut" ? 0 : 64 * (k % 8));
      parts[0].a[k] = parts[1].a[k] = reinterpret_cast<double*>(cut_at - half * 8);
    }
    parts[0].begin = 0;
    parts[0].end = parts[1].begin = half;
    parts[1].end = n;
    return parts;
  }
  if (kind == "spaced" || kind == "spaced_down") {
    parts[0].down = kind == "spaced_down";
    spaced.reserve(kArrays);
    for (int k = 0; k < kArrays; ++k) {
      spaced.emplace_back(n, 1e-3 * k);
      parts[0].a[k] = parts[1].a[k] = spaced.back().data();
    }
    for (int t = 0; t < 2; ++t) {
      parts[t].begin = t == 0 ? 0 : half;
      parts[t].end = t == 0 ? half : n;
    }
    return parts;
  }
  store.reserve(2 * kArrays);  // (the data pointers taken below stay valid either way)
  for (int k = 0; k < kArrays; ++k) {
    if (kind == "separate") {
      for (int t = 0; t < 2; ++t) {
        store.emplace_back(half, 1e-3 * k);
        parts[t].a[k] = store.back().data();
      }
    } else {
      const std::size_t g = kind == "gapped" ? gap : 0;
      store.emplace_back(n + 2 * g, 1e-3 * k);
      parts[0].a[k] = parts[1].a[k] = store.back().data();
    }
  }
  const std::size_t g = kind == "gapped" ? gap : 0;
  parts[0].begin = 0;
  parts[0].end = half;
  parts[1].begin = kind == "separate" ? 0 : half + g;
  parts[1].end = kind == "separate" ? half : n + g;
  return parts;
}

// Mean microseconds per pass of each thread; threads = 1 runs thread 0's part alone.
std::vector<double> run(const std::vector<Part>& parts, int threads, long passes) {
  std::atomic<long> go{0}, done{0};
  std::vector<double> seconds(2, 0.0);
  double sink = 0;
  std::thread worker;
  if (threads == 2)
    worker = std::thread([&] {
      double s = 0;
      for (long p = 1; p <= passes; ++p) {
        while (go.load(std::memory_order_acquire) < p) {}
        const auto t0 = Clock::now();
        s += pass(parts[1].a, parts[1].begin, parts[1].end, false);
        seconds[1] += std::chrono::duration<double>(Clock::now() - t0).count();
        done.fetch_add(1, std::memory_order_acq_rel);
      }
      if (s < 0) std::printf("%g\n", s);
    });
  for (long p = 1; p <= passes; ++p) {
    go.store(p, std::memory_order_release);
    const auto t0 = Clock::now();
    sink += pass(parts[0].a, parts[0].begin, parts[0].end, parts[0].down);
    seconds[0] += std::chrono::duration<double>(Clock::now() - t0).count();
    if (threads == 2)
      while (done.load(std::memory_order_acquire) < p) {}
  }
  if (worker.joinable()) worker.join();
  if (sink < 0) std::printf("%g\n", sink);
  return {seconds[0] / passes * 1e6, seconds[1] / passes * 1e6};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Nanoseconds for one cache line to go from one thread to the other and back: thread 0 writes
// an odd number, thread 1 waits for it and writes the next even one, thread 0 waits for that.
// Every barrier of the step and every pair across its blocks pays such moves, so this is what
// the step's second thread costs it, apart from the work.
double line_round_trip_ns(long trips) {
  alignas(64) std::atomic<long> word{0};
  std::thread echo([&] {
    for (long i = 0; i < trips; ++i) {
      while (word.load(std::memory_order_acquire) != 2 * i + 1) {}
      word.store(2 * i + 2, std::memory_order_release);
    }
  });
  const auto t0 = Clock::now();
  for (long i = 0; i < trips; ++i) {
    word.store(2 * i + 1, std::memory_order_release);
    while (word.load(std::memory_order_acquire) != 2 * i + 2) {}
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  echo.join();
  return s / static_cast<double>(trips) * 1e9;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 844, gap = 512;
  long passes = 200000;
  int reps = 3;
  bool line_only = false;
  for (int a = 1; a < argc; ++a) {
    const std::string k = argv[a];
    if (k == "--line-only") { line_only = true; continue; }
    if (a + 1 >= argc) {
      std::fprintf(stderr, "usage: %s [--n N] [--gap G] [--passes P] [--reps R] [--line-only]\n", argv[0]);
      return 2;
    }
    const char* v = argv[++a];
    if (k == "--n") n = std::strtoul(v, nullptr, 10);
    else if (k == "--gap") gap = std::strtoul(v, nullptr, 10);
    else if (k == "--passes") passes = std::strtol(v, nullptr, 10);
    else if (k == "--reps") reps = std::atoi(v);
    else { std::fprintf(stderr, "unknown option '%s'\n", k.c_str()); return 2; }
  }
  if (n < 2 || passes < 1 || reps < 1) { std::fprintf(stderr, "--n >= 2, --passes >= 1, --reps >= 1\n"); return 2; }
  std::vector<double> trips;
  for (int r = 0; r < reps; ++r) trips.push_back(line_round_trip_ns(100000));
  std::printf("a cache line from one thread to the other and back: %.0f ns (median of %d runs of 100,000)\n",
              median(trips), reps);
  if (line_only) return 0;
  std::printf("N = %zu doubles per array (%d arrays), gap %zu doubles, %ld passes, median of %d runs\n", n, kArrays,
              gap, passes, reps);
  std::printf("%-28s %14s %14s\n", "layout", "thread 0 us", "thread 1 us");
  struct Case { const char* name; const char* kind; int threads; };
  for (const Case c : {Case{"one thread, its half alone", "halves", 1}, Case{"halves (the step's layout)", "halves", 2},
                       Case{"gapped", "gapped", 2}, Case{"separate", "separate", 2}, Case{"spaced", "spaced", 2},
                       Case{"spaced, thread 0 downwards", "spaced_down", 2},
                       Case{"cut on a page boundary", "page_cut", 2}, Case{"cut near a page boundary", "page_cut_staggered", 2}}) {
    std::vector<double> t0, t1;
    for (int r = 0; r < reps; ++r) {
      std::vector<std::vector<double>> store;
      std::vector<sievelab::SpacedArray<double>> spaced;
      const std::vector<Part> parts = layout(c.kind, n, gap, store, spaced);
      const std::vector<double> us = run(parts, c.threads, passes);
      t0.push_back(us[0]);
      t1.push_back(us[1]);
    }
    if (c.threads == 1) std::printf("%-28s %14.2f %14s\n", c.name, median(t0), "-");
    else std::printf("%-28s %14.2f %14.2f\n", c.name, median(t0), median(t1));
  }
  return 0;
}
