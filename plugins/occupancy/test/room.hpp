#pragma once
// A synthetic room with known geometry for tests and benchmarks: walls of a 6 x 5 x 3 m box and a few
// boxes standing in it. Points are sampled on the surfaces, or as hits of rays cast from sensor origins.
#include <Eigen/Core>
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace room {

struct Box {
  Eigen::Vector3f lo, hi;
};

inline const Box kRoom{{0, 0, 0}, {6, 5, 3}};
inline const std::vector<Box> kObstacles = {
    {{1.0f, 1.0f, 0.0f}, {2.6f, 1.8f, 0.75f}},  // table
    {{4.0f, 3.0f, 0.0f}, {4.5f, 3.5f, 1.8f}},   // cabinet
    {{3.0f, 0.3f, 0.0f}, {3.1f, 0.4f, 2.0f}},   // post
};

// Distance along d (unit) from o to the first surface; o inside the room, outside the obstacles.
inline float cast(const Eigen::Vector3f& o, const Eigen::Vector3f& d) {
  float best = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) {  // leaving the room
    if (d[i] > 0) best = std::min(best, (kRoom.hi[i] - o[i]) / d[i]);
    if (d[i] < 0) best = std::min(best, (kRoom.lo[i] - o[i]) / d[i]);
  }
  for (const Box& b : kObstacles) {  // slab test, entering
    float t0 = 0, t1 = std::numeric_limits<float>::max();
    bool hit = true;
    for (int i = 0; i < 3 && hit; ++i) {
      if (d[i] == 0) { hit = o[i] >= b.lo[i] && o[i] <= b.hi[i]; continue; }
      float a = (b.lo[i] - o[i]) / d[i], c = (b.hi[i] - o[i]) / d[i];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
      hit = t0 <= t1;
    }
    if (hit) best = std::min(best, t0);
  }
  return best;
}

// n hits of rays in random directions from `origin`, with 5 mm of range noise.
inline std::vector<Eigen::Vector3f> scan(const Eigen::Vector3f& origin, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<Eigen::Vector3f> out;
  out.reserve(n);
  while (out.size() < n) {
    Eigen::Vector3f d(g(rng), g(rng), g(rng));
    if (d.norm() < 1e-3f) continue;
    d.normalize();
    float t = cast(origin, d) + 0.005f * g(rng);
    out.push_back(origin + t * d);
  }
  return out;
}

inline Eigen::Vector3f origin(unsigned i) {
  std::mt19937 rng(1000 + i);
  std::uniform_real_distribution<float> x(0.5f, 5.5f), y(2.0f, 4.5f), z(1.2f, 1.8f);
  return {x(rng), y(rng), z(rng)};
}

// A fused cloud: hits from many origins.
inline std::vector<Eigen::Vector3f> cloud(std::size_t n, unsigned seed = 7) {
  std::vector<Eigen::Vector3f> out;
  const unsigned views = 20;
  for (unsigned v = 0; v < views; ++v) {
    auto s = scan(origin(v), n / views + (v < n % views ? 1 : 0), seed + v);
    out.insert(out.end(), s.begin(), s.end());
  }
  return out;
}

}  // namespace room
