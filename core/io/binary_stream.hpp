// Little helpers that put plain values, strings and vectors into a byte buffer and read them
// back with every read bounds-checked: a short or damaged file gives a StateFileError, never a
// read past the end. Values are stored in the host's byte order (the file's header records it).
#pragma once
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace sievelab {

// A state file that cannot be used: missing, damaged, of another version or another scene.
class StateFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Where a writer's bytes go, in order, piece by piece.
using ByteSink = std::function<void(std::string_view)>;

// Collects the bytes (bytes()), or hands them to a sink as they come: in pieces of about
// kPieceBytes, a large vector as it is, the rest at flush(). A sink keeps a large state from
// being held whole in memory beside the world it describes.
class ByteWriter {
 public:
  static constexpr std::size_t kPieceBytes = std::size_t{1} << 20;

  ByteWriter() = default;
  explicit ByteWriter(ByteSink sink) : sink_(std::move(sink)) {}

  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_bytes(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T, class A>
  void put_vec(const std::vector<T, A>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    put_bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    put_bytes(s.data(), s.size());
  }
  const std::vector<char>& bytes() const { return bytes_; }
  void flush() {  // (a writer without a sink keeps its bytes)
    if (!sink_ || bytes_.empty()) return;
    sink_(std::string_view(bytes_.data(), bytes_.size()));
    bytes_.clear();
  }

 private:
  void put_bytes(const char* c, std::size_t n) {
    if (sink_ && n >= kPieceBytes) {
      flush();
      sink_(std::string_view(c, n));
      return;
    }
    bytes_.insert(bytes_.end(), c, c + n);
    if (sink_ && bytes_.size() >= kPieceBytes) flush();
  }

  ByteSink sink_;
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
