#include "key_table.hpp"

namespace cellmap::occupancy {
namespace {

std::size_t capacity_for(std::size_t expected) {
  std::size_t c = 16;
  while (c < expected * 2) c <<= 1;
  return c;
}

// Spreads the low 16 bits of v to every third bit (the usual 21-bit magic numbers).
std::uint64_t spread3(std::uint64_t v) {
  v &= 0xffff;
  v = (v | (v << 32)) & 0x1f00000000ffffull;
  v = (v | (v << 16)) & 0x1f0000ff0000ffull;
  v = (v | (v << 8)) & 0x100f00f00f00f00full;
  v = (v | (v << 4)) & 0x10c30c30c30c30c3ull;
  v = (v | (v << 2)) & 0x1249249249249249ull;
  return v;
}

std::uint64_t compact3(std::uint64_t v) {
  v &= 0x1249249249249249ull;
  v = (v ^ (v >> 2)) & 0x10c30c30c30c30c3ull;
  v = (v ^ (v >> 4)) & 0x100f00f00f00f00full;
  v = (v ^ (v >> 8)) & 0x1f0000ff0000ffull;
  v = (v ^ (v >> 16)) & 0x1f00000000ffffull;
  v = (v ^ (v >> 32)) & 0x1fffffull;
  return v;
}

}  // namespace

std::uint64_t morton(PackedKey p) {
  return spread3(p) | (spread3(p >> 16) << 1) | (spread3(p >> 32) << 2);
}

PackedKey from_morton(std::uint64_t m) {
  return compact3(m) | (compact3(m >> 1) << 16) | (compact3(m >> 2) << 32);
}

KeyTable::KeyTable(std::size_t expected) : slots_(capacity_for(expected), kEmptyKey), mask_(slots_.size() - 1) {}

void KeyTable::grow() {
  std::vector<PackedKey> old;
  old.swap(slots_);
  slots_.assign(old.size() * 2, kEmptyKey);
  mask_ = slots_.size() - 1;
  size_ = 0;
  for (PackedKey k : old)
    if (k != kEmptyKey) insert(k);
}

std::vector<PackedKey> KeyTable::keys() const {
  std::vector<PackedKey> out;
  out.reserve(size_);
  for (PackedKey k : slots_)
    if (k != kEmptyKey) out.push_back(k);
  return out;
}

void KeyTable::clear() {
  std::fill(slots_.begin(), slots_.end(), kEmptyKey);
  size_ = 0;
}

KeyValueTable::KeyValueTable(std::size_t expected)
    : keys_(capacity_for(expected), kEmptyKey), values_(keys_.size(), 0.0f), mask_(keys_.size() - 1) {}

void KeyValueTable::grow() {
  std::vector<PackedKey> old_keys;
  std::vector<float> old_values;
  old_keys.swap(keys_);
  old_values.swap(values_);
  keys_.assign(old_keys.size() * 2, kEmptyKey);
  values_.assign(keys_.size(), 0.0f);
  mask_ = keys_.size() - 1;
  size_ = 0;
  for (std::size_t i = 0; i < old_keys.size(); ++i)
    if (old_keys[i] != kEmptyKey) (*this)[old_keys[i]] = old_values[i];
}

void KeyValueTable::append_morton(std::vector<std::pair<std::uint64_t, float>>& out) const {
  for (std::size_t i = 0; i < keys_.size(); ++i)
    if (keys_[i] != kEmptyKey) out.emplace_back(morton(keys_[i]), values_[i]);
}

}  // namespace cellmap::occupancy
