// Little helpers that put plain values, strings and vectors into a byte buffer and read them
// back with every read bounds-checked: a short or damaged file gives a StateFileError, never a
// read past the end. Values are stored in the host's byte order (the file's header records it).
#pragma once
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace sievelab {

// A state file that cannot be used: missing, damaged, of another version or another scene.
class StateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ByteWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* c = reinterpret_cast<const char*>(&v);
    bytes_.insert(bytes_.end(), c, c + sizeof(T));
  }
  template <class T, class A>
  void put_vec(const std::vector<T, A>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    const auto* c = reinterpret_cast<const char*>(v.data());
    bytes_.insert(bytes_.end(), c, c + v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.insert(bytes_.end(), s.begin(), s.end());
  }
  const std::vector<char>& bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  template <class T, class A = std::allocator<T>>
  std::vector<T, A> get_vec() {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (size_ - pos_) / sizeof(T)) throw StateFileError("state file is damaged: a list is longer than the file");
    std::vector<T, A> v(n);
    if (n) std::memcpy(v.data(), take(n * sizeof(T)), n * sizeof(T));
    return v;
  }
  // into an array of any allocator (the particles' arrays)
  template <class V>
  void get_vec_into(V& v) { v = get_vec<typename V::value_type, typename V::allocator_type>(); }
  std::string get_string() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > size_ - pos_) throw StateFileError("state file is damaged: a text is longer than the file");
    const char* c = take(n);
    return std::string(c, c + n);
  }
  bool at_end() const { return pos_ == size_; }

 private:
  const char* take(std::size_t n) {
    if (n > size_ - pos_) throw StateFileError("state file is damaged: it ends in the middle of a record");
    const char* c = data_ + pos_;
    pos_ += n;
    return c;
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace sievelab
