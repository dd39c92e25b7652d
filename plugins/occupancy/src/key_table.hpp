#pragma once
// Packed OctoMap keys and open-addressing tables for them. octomap::KeySet is a node-based tr1 hash set
// (one allocation per key, no reserve in 1.9.7); these flat tables are what makes the fast paths fast.
#include <cstddef>
#include <cstdint>
#include <vector>
// OcTreeKey.h uses uint16_t, size_t and std::vector without including them.
#include <octomap/OcTreeKey.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace cellmap::occupancy {

// x | y << 16 | z << 32; never equal to kEmptyKey.
using PackedKey = std::uint64_t;
constexpr PackedKey kEmptyKey = ~PackedKey(0);

inline PackedKey pack(const octomap::OcTreeKey& k) {
  return PackedKey(k[0]) | (PackedKey(k[1]) << 16) | (PackedKey(k[2]) << 32);
}
inline octomap::OcTreeKey unpack(PackedKey p) {
  return octomap::OcTreeKey(std::uint16_t(p), std::uint16_t(p >> 16), std::uint16_t(p >> 32));
}

// Interleaves the key bits so that sorting visits cells depth-first in OctoMap's child order
// (child index = x + 2y + 4z at every level).
std::uint64_t morton(PackedKey p);
PackedKey from_morton(std::uint64_t m);

inline std::uint64_t hash_key(PackedKey p) {
  p ^= p >> 29;
  p *= 0xbf58476d1ce4e5b9ull;
  p ^= p >> 32;
  return p;
}

// A set of packed keys, linear probing, grows at 50% load.
class KeyTable {
 public:
  explicit KeyTable(std::size_t expected = 1024);
  // True when the key was not there before.
  bool insert(PackedKey k) {
    if ((size_ + 1) * 2 > slots_.size()) grow();
    std::size_t i = hash_key(k) & mask_;
    while (true) {
      PackedKey s = slots_[i];
      if (s == k) return false;
      if (s == kEmptyKey) { slots_[i] = k; ++size_; return true; }
      i = (i + 1) & mask_;
    }
  }
  bool contains(PackedKey k) const {
    std::size_t i = hash_key(k) & mask_;
    while (true) {
      PackedKey s = slots_[i];
      if (s == k) return true;
      if (s == kEmptyKey) return false;
      i = (i + 1) & mask_;
    }
  }
  std::size_t size() const { return size_; }
  std::vector<PackedKey> keys() const;
  void clear();

 private:
  void grow();
  std::vector<PackedKey> slots_;
  std::size_t mask_ = 0, size_ = 0;
};

// Packed key -> log-odds, same probing scheme.
class KeyValueTable {
 public:
  explicit KeyValueTable(std::size_t expected = 1024);
  // The value slot for k, created as 0 (OctoMap's initial log-odds of a new node).
  float& operator[](PackedKey k) {
    if ((size_ + 1) * 2 > keys_.size()) grow();
    std::size_t i = hash_key(k) & mask_;
    while (true) {
      PackedKey s = keys_[i];
      if (s == k) return values_[i];
      if (s == kEmptyKey) { keys_[i] = k; values_[i] = 0.0f; ++size_; return values_[i]; }
      i = (i + 1) & mask_;
    }
  }
  std::size_t size() const { return size_; }
  // (morton code, value) of every entry.
  void append_morton(std::vector<std::pair<std::uint64_t, float>>& out) const;

 private:
  void grow();
  std::vector<PackedKey> keys_;
  std::vector<float> values_;
  std::size_t mask_ = 0, size_ = 0;
};

}  // namespace cellmap::occupancy
