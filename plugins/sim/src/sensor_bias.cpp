#include "sensor_bias.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace cellmap::sim {
namespace {

// One row of the paper's Table I: the mean reading minus the true distance (m) at its five points.
struct TableRow {
  double centre, top, right, bottom, left;
};
constexpr TableRow kAt1m{1.05233 - 1, 1.01907 - 1, 1.0138 - 1, 0.88813 - 1, 1.018 - 1};
constexpr TableRow kAt2m{2.00907 - 2, 2.00907 - 2, 2.00387 - 2, 2.0458 - 2, 2.00567 - 2};
// The table's points lie halfway from the image centre to each edge (the paper's Fig. 1(a) shows five points; it
// does not give them in pixels). Beyond them the table's value holds.
constexpr double kPoint = 0.5;

// Through (-kPoint, minus), (0, centre), (kPoint, plus), on s clamped to [-kPoint, kPoint]; less the centre.
double quadratic(double s, double minus, double centre, double plus) {
  s = std::clamp(s, -kPoint, kPoint);
  return (plus - minus) / (2 * kPoint) * s + ((plus + minus) / 2 - centre) / (kPoint * kPoint) * s * s;
}

// x, y: the pixel's position across the image, -1 at the left / top edge, 1 at the right / bottom.
double table_one(const TableRow& t, double x, double y) {
  return t.centre + quadratic(x, t.left, t.centre, t.right) + quadratic(y, t.top, t.centre, t.bottom);
}

// Four plane waves over the image of 1.4 to 3 image widths, random directions and phases, scaled so the largest
// |value| over the rays is `amplitude`.
std::vector<float> smooth_field(const RayTable& rays, double amplitude, std::uint64_t seed) {
  std::mt19937_64 rng(seed * 0x2545F4914F6CDD1Dull + 0x51ED27);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  struct Wave {
    double kx, ky, phase, weight;
  };
  std::vector<Wave> waves;
  for (int k = 0; k < 4; ++k) {
    const double length = 1.4 + 1.6 * uni(rng), dir = 2 * M_PI * uni(rng);
    waves.push_back({std::cos(dir) / length, std::sin(dir) / length, 2 * M_PI * uni(rng), 0.5 + uni(rng)});
  }
  std::vector<float> f(rays.rays.size(), 0.0f);
  double largest = 0;
  for (int v = 0; v < rays.height; ++v)
    for (int u = 0; u < rays.width; ++u) {
      const std::size_t i = std::size_t(v) * rays.width + u;
      if (rays.rays[i].squaredNorm() == 0) continue;
      const double x = (u + 0.5) / rays.width, y = (v + 0.5) / rays.height;
      double s = 0;
      for (const auto& w : waves) s += w.weight * std::cos(2 * M_PI * (w.kx * x + w.ky * y) + w.phase);
      f[i] = static_cast<float>(s);
      largest = std::max(largest, std::abs(s));
    }
  if (largest > 0)
    for (auto& b : f) b = static_cast<float>(b * amplitude / largest);
  return f;
}

}  // namespace

SensorBias::SensorBias(const RayTable& rays, const BiasParams& p, std::uint64_t seed) {
  const std::size_t n = rays.rays.size();
  at_1m_.assign(n, 0.0f);
  if (p.form == BiasForm::Smooth) at_1m_ = smooth_field(rays, p.amplitude, seed);
  if (p.form == BiasForm::Scale) per_metre_ = p.amplitude / 2.0;
  if (p.form == BiasForm::Wiggle) wiggle_ = p.amplitude, period_ = p.period;
  const double widest = std::max(rays.max_angle, 1e-6);
  at_2m_ = at_1m_;
  for (int v = 0; v < rays.height; ++v)
    for (int u = 0; u < rays.width; ++u) {
      const std::size_t i = std::size_t(v) * rays.width + u;
      if (rays.rays[i].squaredNorm() == 0) continue;
      const double x = 2 * (u + 0.5) / rays.width - 1, y = 2 * (v + 0.5) / rays.height - 1;
      double b1 = at_1m_[i], b2 = at_2m_[i];
      if (p.form == BiasForm::Radial) {
        const double a = std::acos(std::clamp(double(rays.rays[i].z()), -1.0, 1.0)) / widest;
        b1 = b2 = p.center + p.edge * a * a;
      } else if (p.form == BiasForm::Rows) {
        b1 = b2 = p.amplitude * (y + 1) / 2;
      } else if (p.form == BiasForm::TableOne) {
        b1 = table_one(kAt1m, x, y);
        b2 = table_one(kAt2m, x, y);
      }
      at_1m_[i] = static_cast<float>(b1);
      at_2m_[i] = static_cast<float>(b2);
    }
}

double SensorBias::at(std::size_t pixel, double range) const {
  if (per_metre_ != 0) return per_metre_ * range;
  if (wiggle_ != 0) return wiggle_ * std::sin(2 * M_PI * range / period_);
  // Linear in the range between the table's 1 m and 2 m; its value beyond them.
  const double w = std::clamp(range - 1.0, 0.0, 1.0);
  return (1 - w) * at_1m_[pixel] + w * at_2m_[pixel];
}

}  // namespace cellmap::sim
