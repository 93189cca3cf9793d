// Internal helpers shared by mcap_writer.cpp and mcap_reader.cpp. Not part of the public API.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <string_view>

namespace terrace::mcap::detail {

uint32_t crc32Update(uint32_t crc, const void* data, size_t n);  // zlib crc32 (IEEE), chunked for size_t
inline uint32_t crc32(const void* data, size_t n) { return crc32Update(0, data, n); }

// Growable byte buffer without zero-filling; capacity is kept across clear().
class Buf {
 public:
  Buf() = default;
  Buf(const Buf&) = delete;
  Buf& operator=(const Buf&) = delete;
  Buf(Buf&& o) noexcept : p_(o.p_), n_(o.n_), cap_(o.cap_) { o.p_ = nullptr; o.n_ = o.cap_ = 0; }
  Buf& operator=(Buf&& o) noexcept {
    if (this != &o) {
      std::free(p_);
      p_ = o.p_; n_ = o.n_; cap_ = o.cap_;
      o.p_ = nullptr; o.n_ = o.cap_ = 0;
    }
    return *this;
  }
  ~Buf() { std::free(p_); }

  uint8_t* data() { return p_; }
  const uint8_t* data() const { return p_; }
  size_t size() const { return n_; }
  size_t capacity() const { return cap_; }
  void clear() { n_ = 0; }
  void reserve(size_t c) {
    if (c <= cap_) return;
    size_t nc = cap_ ? cap_ : 256;
    while (nc < c) nc = nc * 2 > nc ? nc * 2 : c;
    void* np = std::realloc(p_, nc);
    if (!np) throw std::bad_alloc();
    p_ = static_cast<uint8_t*>(np);
    cap_ = nc;
  }
  // Grows the size by n and returns a pointer to the new (uninitialised) bytes.
  uint8_t* extend(size_t n) {
    if (cap_ - n_ < n) reserve(n_ + n);
    uint8_t* r = p_ + n_;
    n_ += n;
    return r;
  }
  void resize(size_t n) {
    reserve(n);
    n_ = n;
  }
  void append(const void* src, size_t n) {
    if (n) std::memcpy(extend(n), src, n);
  }
  void u8(uint8_t v) { *extend(1) = v; }
  void u16(uint16_t v) { put(v); }
  void u32(uint32_t v) { put(v); }
  void u64(uint64_t v) { put(v); }
  void str(std::string_view s) {  // u32 length + bytes
    u32(static_cast<uint32_t>(s.size()));
    append(s.data(), s.size());
  }
  void patchU32(size_t at, uint32_t v) { std::memcpy(p_ + at, &v, 4); }
  void patchU64(size_t at, uint64_t v) { std::memcpy(p_ + at, &v, 8); }
  std::string_view view() const { return {reinterpret_cast<const char*>(p_), n_}; }

 private:
  template <class T>
  void put(T v) {  // little-endian host (x86-64); static_assert below
    std::memcpy(extend(sizeof(T)), &v, sizeof(T));
  }
  uint8_t* p_ = nullptr;
  size_t n_ = 0, cap_ = 0;
};

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "terrace::mcap assumes a little-endian host");

}  // namespace terrace::mcap::detail
