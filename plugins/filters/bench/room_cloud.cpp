#include "room_cloud.hpp"

#include <random>

namespace cellmap::filters::bench {
namespace {

struct Rect {  // origin + s * u + t * v, s, t in [0, 1]
  Eigen::Vector3f o, u, v;
  float area() const { return u.cross(v).norm(); }
};

void add_box(std::vector<Rect>& r, Eigen::Vector3f lo, Eigen::Vector3f size) {
  const Eigen::Vector3f x(size.x(), 0, 0), y(0, size.y(), 0), z(0, 0, size.z());
  r.push_back({lo + z, x, y});  // top
  r.push_back({lo, x, z});
  r.push_back({lo + y, x, z});
  r.push_back({lo, y, z});
  r.push_back({lo + x, y, z});
}

}  // namespace

std::vector<Eigen::Vector3f> room_cloud(std::size_t points, std::uint32_t seed) {
  const float W = 5, D = 4, H = 2.6f;
  std::vector<Rect> rects = {
      {{0, 0, 0}, {W, 0, 0}, {0, D, 0}}, {{0, 0, H}, {W, 0, 0}, {0, D, 0}}, {{0, 0, 0}, {W, 0, 0}, {0, 0, H}},
      {{0, D, 0}, {W, 0, 0}, {0, 0, H}}, {{0, 0, 0}, {0, D, 0}, {0, 0, H}}, {{W, 0, 0}, {0, D, 0}, {0, 0, H}}};
  add_box(rects, {1.5f, 1.2f, 0.72f}, {1.6f, 0.9f, 0.03f});  // table top
  for (auto [x, y] : {std::pair{1.55f, 1.25f}, {3.0f, 1.25f}, {1.55f, 2.0f}, {3.0f, 2.0f}})
    add_box(rects, {x, y, 0}, {0.05f, 0.05f, 0.72f});
  add_box(rects, {1.8f, 1.4f, 0.75f}, {0.3f, 0.2f, 0.25f});
  add_box(rects, {2.6f, 1.7f, 0.75f}, {0.2f, 0.2f, 0.15f});
  add_box(rects, {4.0f, 0.5f, 0}, {0.6f, 0.5f, 0.5f});
  add_box(rects, {0.4f, 3.0f, 0}, {0.8f, 0.6f, 0.9f});
  std::vector<float> cum;
  float total = 0;
  for (const auto& r : rects) cum.push_back(total += r.area());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u01(0, 1);
  std::normal_distribution<float> noise(0, 0.0025f);
  std::vector<Eigen::Vector3f> out;
  out.reserve(points);
  const std::size_t strays = points / 200;
  for (std::size_t i = 0; i + strays < points; ++i) {
    const float a = u01(rng) * total;
    const auto& r = rects[std::lower_bound(cum.begin(), cum.end(), a) - cum.begin()];
    out.push_back(r.o + u01(rng) * r.u + u01(rng) * r.v + Eigen::Vector3f(noise(rng), noise(rng), noise(rng)));
  }
  for (std::size_t i = 0; i < strays; ++i) out.emplace_back(W * u01(rng), D * u01(rng), H * u01(rng));
  return out;
}

}  // namespace cellmap::filters::bench
