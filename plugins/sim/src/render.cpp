#include "render.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace cellmap::sim {

double true_range(const Bvh& bvh, const Eigen::Vector3f& o, const Eigen::Vector3f& d, double max_range) {
  const Hit h = bvh.intersect(o, d, static_cast<float>(max_range));
  return h.hit ? h.t : 0.0;
}

FrameImages render_frame(const Bvh& bvh, const RayTable& rays, const Eigen::Isometry3d& cam, const NoiseParams& np,
                         std::uint64_t seed, std::uint64_t frame) {
  return render_frame(bvh, rays, cam, np, SensorBias(rays, np.bias, seed), seed, frame);
}

FrameImages render_frame(const Bvh& bvh, const RayTable& rays, const Eigen::Isometry3d& cam, const NoiseParams& np,
                         const SensorBias& bias, std::uint64_t seed, std::uint64_t frame) {
  const int W = rays.width, H = rays.height;
  const std::size_t N = std::size_t(W) * H;
  std::vector<float> range(N, 0.0f), cosine(N, 0.0f);
  const Eigen::Matrix3f R = cam.linear().cast<float>();
  const Eigen::Vector3f o = cam.translation().cast<float>();
  const float cos_grazing = static_cast<float>(std::cos(np.grazing_deg * M_PI / 180.0));
  for (std::size_t i = 0; i < N; ++i) {
    if (rays.rays[i].squaredNorm() == 0) continue;
    const Eigen::Vector3f d = R * rays.rays[i];
    const Hit h = bvh.intersect(o, d, static_cast<float>(np.max_range + 1.0));
    if (!h.hit) continue;
    const float c = std::abs(bvh.normal(h.triangle).dot(d));
    if (np.enabled && c < cos_grazing) continue;
    range[i] = h.t;
    cosine[i] = c;
  }

  FrameImages out;
  out.depth.assign(N, 0);
  out.ab.assign(N, 0);
  std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull ^ (frame + 1) * 0xD1B54A32D192ED03ull);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) {
      const std::size_t i = std::size_t(v) * W + u;
      double r = range[i];
      if (r <= 0) continue;
      if (np.enabled) {
        if (uni(rng) < np.dropout) continue;
        r += bias.at(i, range[i]) + np.range_std * gauss(rng);
        // Mixed pixels: a pixel straddling a depth jump reports something between both surfaces.
        double jump = 0;
        if (u + 1 < W && range[i + 1] > 0 && std::abs(range[i + 1] - range[i]) > 0.1) jump = range[i + 1];
        else if (v + 1 < H && range[i + W] > 0 && std::abs(range[i + W] - range[i]) > 0.1) jump = range[i + W];
        bool flew = false;
        if (jump > 0 && uni(rng) < np.edge_flying) {
          r += uni(rng) * (jump - range[i]);
          flew = true;
        }
        if (range[i] > np.flying_start && uni(rng) < np.flying_rate * (range[i] - np.flying_start)) {
          r += np.flying_std * gauss(rng);
          flew = true;
        }
        out.flying += flew;
      }
      if (r < np.min_range || r > np.max_range) continue;
      const long mm = std::lround(r * 1000.0);
      out.depth[i] = static_cast<std::uint16_t>(std::clamp(mm, 1L, 65535L));
      out.ab[i] = static_cast<std::uint16_t>(std::clamp(std::lround(2000.0 * cosine[i] / (r * r)), 1L, 65535L));
    }
  return out;
}

}  // namespace cellmap::sim
