#pragma once
#include <cstdint>

namespace cellmap::mapping {

// SplitMix64: one 64-bit word of state, so a generator per fixed chunk of samples is free to create, and
// seeding chunk k from (seed, k) makes the output independent of how chunks are spread over threads.
struct SplitMix64 {
  std::uint64_t state;
  explicit SplitMix64(std::uint64_t s) : state(s) {}
  std::uint64_t operator()() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

inline SplitMix64 chunk_generator(std::uint64_t seed, std::uint64_t chunk) {
  SplitMix64 mix(seed ^ 0x2545F4914F6CDD1Dull);
  const std::uint64_t a = mix();
  SplitMix64 g(a ^ (chunk * 0xD1342543DE82EF95ull + 0x632BE59BD9B4E019ull));
  g();
  return g;
}

}  // namespace cellmap::mapping
