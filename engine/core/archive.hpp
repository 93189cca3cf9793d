#pragma once
// Binary archive for snapshots: every component's state is written and read
// through these two classes, field by field, little-endian, with section tags so
// a mismatched snapshot is reported by name rather than silently misread.
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace terrace {

struct ArchiveError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class ArchiveWriter {
 public:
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
  void raw(const void* p, std::size_t n) {
    if (n > 0) buf_.append(static_cast<const char*>(p), n);
  }
  std::string buf_;
};

class ArchiveReader {
 public:
  explicit ArchiveReader(std::string_view bytes) : data_(bytes) {}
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
