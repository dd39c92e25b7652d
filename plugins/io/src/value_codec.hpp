#pragma once
#include <cstdint>
#include <cstring>

#include "file_buffer.hpp"

namespace cellmap::io {

// A scalar type as PCD (type letter + size) and PLY (names) describe it.
enum class Scalar : std::uint8_t { F4, F8, I1, I2, I4, I8, U1, U2, U4, U8 };

inline int scalar_size(Scalar s) {
  switch (s) {
    case Scalar::I1: case Scalar::U1: return 1;
    case Scalar::I2: case Scalar::U2: return 2;
    case Scalar::F4: case Scalar::I4: case Scalar::U4: return 4;
    default: return 8;
  }
}

inline Scalar pcd_scalar(char type, int size) {
  if (type == 'F') return size == 8 ? Scalar::F8 : Scalar::F4;
  const bool u = type == 'U';
  switch (size) {
    case 1: return u ? Scalar::U1 : Scalar::I1;
    case 2: return u ? Scalar::U2 : Scalar::I2;
    case 4: return u ? Scalar::U4 : Scalar::I4;
    default: return u ? Scalar::U8 : Scalar::I8;
  }
}

template <bool BigEndian, class T>
inline T load_as(const char* p) {
  if constexpr (BigEndian) return load_be<T>(p);
  else return load_le<T>(p);
}

// The value at p as a double (coordinates in integer fields are taken at face value).
template <bool BigEndian = false>
inline double load_scalar(const char* p, Scalar s) {
  switch (s) {
    case Scalar::F4: return load_as<BigEndian, float>(p);
    case Scalar::F8: return load_as<BigEndian, double>(p);
    case Scalar::I1: return static_cast<std::int8_t>(*p);
    case Scalar::U1: return static_cast<std::uint8_t>(*p);
    case Scalar::I2: return load_as<BigEndian, std::int16_t>(p);
    case Scalar::U2: return load_as<BigEndian, std::uint16_t>(p);
    case Scalar::I4: return load_as<BigEndian, std::int32_t>(p);
    case Scalar::U4: return load_as<BigEndian, std::uint32_t>(p);
    case Scalar::I8: return static_cast<double>(load_as<BigEndian, std::int64_t>(p));
    case Scalar::U8: return static_cast<double>(load_as<BigEndian, std::uint64_t>(p));
  }
  return 0;
}

template <bool BigEndian = false>
inline float load_float(const char* p, Scalar s) {
  if (s == Scalar::F4) return load_as<BigEndian, float>(p);
  return static_cast<float>(load_scalar<BigEndian>(p, s));
}

}  // namespace cellmap::io
