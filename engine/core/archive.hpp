#pragma once
// Binary archive for snapshots: every component's state is written and read
// through these two classes, field by field, little-endian, with section tags so
// a mismatched snapshot is reported by name rather than silently misread.
//
// A state struct lists its fields once, for both directions:
//   template <class A, class S> static void fields(A& a, S& s) { a(s.t0, s.x, s.legs); }
// (S is the struct itself, const when saving) and `out(state)` / `in(state)`
// write or read it. Fields compose: bool, integers, enums, double, std::string,
// std::array, std::vector, std::pair, Eigen matrices and quaternions, and any
// struct with `fields`. A field needing work on load (rebuilding derived data)
// asks `A::kLoading`.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace terrace {

struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

template <class T, class A, class = void>
struct HasFields : std::false_type {};
template <class T, class A>
struct HasFields<T, A, std::void_t<decltype(T::fields(std::declval<A&>(), std::declval<T&>()))>> : std::true_type {};

class ArchiveWriter {
 public:
  static constexpr bool kLoading = false;
  template <class... T>
  void operator()(const T&... v) {
    (put(v), ...);
  }

  void u8(std::uint8_t v) { raw(&v, 1); }
  void u32(std::uint32_t v) { raw(&v, 4); }
  void u64(std::uint64_t v) { raw(&v, 8); }
  void i64(std::int64_t v) { raw(&v, 8); }
  void f64(double v) { raw(&v, 8); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void str(std::string_view s) {
    u64(s.size());
    raw(s.data(), s.size());
  }
  void f64s(const double* v, std::size_t n) {
    u64(n);
    raw(v, n * sizeof(double));
  }
  // A named section marker, checked on load.
  void tag(std::string_view name) { str(name); }
  const std::string& bytes() const { return buf_; }

 private:
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      boolean(v);
    } else if constexpr (std::is_enum_v<T>) {
      i64(static_cast<std::int64_t>(v));
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      i64(v);
    } else if constexpr (std::is_integral_v<T>) {
      u64(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      f64(v);
    } else if constexpr (std::is_convertible_v<const T&, std::string_view>) {
      str(v);
    } else if constexpr (std::is_base_of_v<Eigen::PlainObjectBase<T>, T>) {
      if constexpr (T::RowsAtCompileTime == Eigen::Dynamic) u64(static_cast<std::uint64_t>(v.rows()));
      if constexpr (T::ColsAtCompileTime == Eigen::Dynamic) u64(static_cast<std::uint64_t>(v.cols()));
      f64s(v.data(), static_cast<std::size_t>(v.size()));
    } else if constexpr (std::is_base_of_v<Eigen::QuaternionBase<T>, T>) {
      f64s(v.coeffs().data(), 4);
    } else if constexpr (HasFields<T, ArchiveWriter>::value) {
      T::fields(*this, v);
    } else {
      putRange(v);
    }
  }
  template <class T, std::size_t N>
  void putRange(const std::array<T, N>& v) {
    for (const T& x : v) put(x);
  }
  template <class T>
  void putRange(const std::vector<T>& v) {
    u64(v.size());
    for (const auto& x : v) put(static_cast<const T&>(x));
  }
  template <class T, class U>
  void putRange(const std::pair<T, U>& v) {
    put(v.first);
    put(v.second);
  }

  void raw(const void* p, std::size_t n) {
    if (n > 0) buf_.append(static_cast<const char*>(p), n);
  }
  std::string buf_;
};

class ArchiveReader {
 public:
  static constexpr bool kLoading = true;
  explicit ArchiveReader(std::string_view bytes) : data_(bytes) {}
  template <class... T>
  void operator()(T&... v) {
    (get(v), ...);
  }

  std::uint8_t u8() { return get<std::uint8_t>(); }
  std::uint32_t u32() { return get<std::uint32_t>(); }
  std::uint64_t u64() { return get<std::uint64_t>(); }
  std::int64_t i64() { return get<std::int64_t>(); }
  double f64() { return get<double>(); }
  bool boolean() { return u8() != 0; }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s(data_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  void f64s(double* v, std::size_t n) {
    const std::uint64_t m = u64();
    if (m != n)
      throw ArchiveError("snapshot: expected " + std::to_string(n) + " values, found " + std::to_string(m));
    need(n * sizeof(double));
    if (n == 0) return;  // v may be null (an empty vector's data())
    std::memcpy(v, data_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
  }
  void tag(std::string_view name) {
    const std::string got = str();
    if (got != name) throw ArchiveError("snapshot: expected section '" + std::string(name) + "', found '" + got + "'");
  }
  bool atEnd() const { return pos_ == data_.size(); }

 private:
  template <class T>
  void get(T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      v = boolean();
    } else if constexpr (std::is_enum_v<T>) {
      v = static_cast<T>(i64());
    } else if constexpr (std::is_integral_v<T> && std::is_signed_v<T>) {
      v = static_cast<T>(i64());
    } else if constexpr (std::is_integral_v<T>) {
      v = static_cast<T>(u64());
    } else if constexpr (std::is_floating_point_v<T>) {
      v = f64();
    } else if constexpr (std::is_same_v<T, std::string>) {
      v = str();
    } else if constexpr (std::is_base_of_v<Eigen::PlainObjectBase<T>, T>) {
      Eigen::Index rows = T::RowsAtCompileTime, cols = T::ColsAtCompileTime;
      if constexpr (T::RowsAtCompileTime == Eigen::Dynamic) rows = static_cast<Eigen::Index>(count(8));
      if constexpr (T::ColsAtCompileTime == Eigen::Dynamic) cols = static_cast<Eigen::Index>(count(8));
      if (rows > 0 && cols > 0) need(static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) * 8);
      v.resize(rows, cols);
      f64s(v.data(), static_cast<std::size_t>(v.size()));
    } else if constexpr (std::is_base_of_v<Eigen::QuaternionBase<T>, T>) {
      f64s(v.coeffs().data(), 4);
    } else if constexpr (HasFields<T, ArchiveReader>::value) {
      T::fields(*this, v);
    } else {
      getRange(v);
    }
  }
  template <class T, std::size_t N>
  void getRange(std::array<T, N>& v) {
    for (T& x : v) get(x);
  }
  template <class T>
  void getRange(std::vector<T>& v) {
    // Every element takes at least a byte: a corrupt count cannot allocate past the data.
    const std::uint64_t n = count(1);
    v.assign(n, T{});
    for (std::size_t i = 0; i < n; ++i) {
      T x{};
      get(x);
      v[i] = std::move(x);
    }
  }
  template <class T, class U>
  void getRange(std::pair<T, U>& v) {
    get(v.first);
    get(v.second);
  }
  // A length of at least `bytes_each` bytes per element, checked against what is left.
  std::uint64_t count(std::uint64_t bytes_each) {
    const std::uint64_t n = u64();
    if (n > (data_.size() - pos_) / bytes_each) throw ArchiveError("snapshot: bad length " + std::to_string(n) + " at byte " + std::to_string(pos_));
    return n;
  }
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  void need(std::uint64_t n) const {
    if (n > data_.size() - pos_) throw ArchiveError("snapshot: truncated at byte " + std::to_string(pos_));
  }
  std::string_view data_;
  std::size_t pos_ = 0;
};

}  // namespace terrace
