#pragma once
#include <cstdint>

namespace cellmap::mapping {

// SplitMix64: turns (seed, stream index) into well-spread generator states.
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

// wyrand (Wang Yi): one 64x64->128 multiply per draw, a third of SplitMix64's cost in the sampler's inner loop,
// and it passes PractRand and BigCrush. One word of state, so a generator per stream is free to create.
struct WyRand {
  std::uint64_t state;
  explicit WyRand(std::uint64_t s) : state(s) {}
  std::uint64_t operator()() {
    state += 0xA0761D6478BD642Full;
    const __uint128_t t = static_cast<__uint128_t>(state) * (state ^ 0xE7037ED1A0B428DBull);
    return static_cast<std::uint64_t>(t >> 64) ^ static_cast<std::uint64_t>(t);
  }
};

// Generator for stream `index` of `seed`: seeding each fixed chunk of work this way makes the output
// independent of how chunks are spread over threads.
inline WyRand stream_generator(std::uint64_t seed, std::uint64_t index) {
  SplitMix64 mix(seed ^ 0x2545F4914F6CDD1Dull);
  const std::uint64_t a = mix();
  SplitMix64 g(a ^ (index * 0xD1342543DE82EF95ull + 0x632BE59BD9B4E019ull));
  g();
  return WyRand(g());
}

}  // namespace cellmap::mapping
