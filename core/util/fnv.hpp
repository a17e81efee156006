// FNV-1a, 64 bit: a fast, portable hash of bytes, for the state hash of the determinism tests
// and the checksum of state files (it catches truncation and flipped bits, not tampering).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace sievelab {

class Fnv {
 public:
  void bytes(const void* data, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ c[i]) * 1099511628211ull;
  }
  template <class T, class A>
  void vec(const std::vector<T, A>& v) { bytes(v.data(), v.size() * sizeof(T)); }
  template <class T>
  void value(const T& v) { bytes(&v, sizeof(T)); }
  std::uint64_t get() const { return h_; }

 private:
  std::uint64_t h_ = 1469598103934665603ull;
};

}  // namespace sievelab
