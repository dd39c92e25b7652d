#pragma once
// Little-endian packing for the hl2ss protocol: every stream is little-endian, whatever the host is.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "cellmap/error.hpp"

namespace cellmap::hl2ss {

using Bytes = std::vector<unsigned char>;

class Writer {
 public:
  Writer& u8(std::uint8_t v) { return raw(&v, 1); }
  Writer& u32(std::uint32_t v) { return le(v); }
  Writer& u64(std::uint64_t v) { return le(v); }
  Writer& f32(float v) {
    std::uint32_t u;
    std::memcpy(&u, &v, 4);
    return le(u);
  }
  Writer& f64(double v) {
    std::uint64_t u;
    std::memcpy(&u, &v, 8);
    return le(u);
  }
  Writer& bytes(const void* p, std::size_t n) { return raw(p, n); }
  Bytes& data() { return data_; }

 private:
  template <class T>
  Writer& le(T v) {
    for (std::size_t i = 0; i < sizeof(T); ++i) data_.push_back(static_cast<unsigned char>(v >> (8 * i)));
    return *this;
  }
  Writer& raw(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    data_.insert(data_.end(), c, c + n);
    return *this;
  }
  Bytes data_;
};

// Reads fields in order; a read past the end throws Error naming `what` and the field's offset.
class Reader {
 public:
  Reader(const unsigned char* p, std::size_t n, std::string what) : p_(p), n_(n), what_(std::move(what)) {}
  std::uint8_t u8() { return take(1)[0]; }
  std::uint32_t u32() { return static_cast<std::uint32_t>(le(4)); }
  std::uint64_t u64() { return le(8); }
  float f32() {
    const auto u = static_cast<std::uint32_t>(le(4));
    float v;
    std::memcpy(&v, &u, 4);
    return v;
  }
  double f64() {
    const auto u = le(8);
    double v;
    std::memcpy(&v, &u, 8);
    return v;
  }
  const unsigned char* take(std::size_t n) {
    if (n > n_ - pos_)
      throw Error(what_ + ": " + std::to_string(n_) + " bytes, a field at byte " + std::to_string(pos_) + " needs " +
                  std::to_string(n));
    const unsigned char* at = p_ + pos_;
    pos_ += n;
    return at;
  }
  std::size_t left() const { return n_ - pos_; }

 private:
  std::uint64_t le(std::size_t n) {
    const unsigned char* b = take(n);
    std::uint64_t v = 0;
    for (std::size_t i = 0; i < n; ++i) v |= static_cast<std::uint64_t>(b[i]) << (8 * i);
    return v;
  }
  const unsigned char* p_;
  std::size_t n_;
  std::size_t pos_ = 0;
  std::string what_;
};

}  // namespace cellmap::hl2ss
