#include "cloud_stats.hpp"

#include <algorithm>
#include <limits>
#include <vector>

namespace cellmap::io {

CloudStats compute_stats(const PointCloud& cloud, int threads) {
  CloudStats s;
  s.points = cloud.size();
  s.has_normals = cloud.has_normals();
  s.has_colors = cloud.has_colors();
  if (cloud.empty()) return s;
  const std::size_t n = cloud.size();
  const float* p = cloud.points.front().data();  // Vector3f is three packed floats
  // Small clouds are not worth waking threads for.
  const int t = n < (1u << 16) ? 1 : std::max(1, threads);
  struct Part {
    float lo[3], hi[3];
    double sum[3];
  };
  std::vector<Part> parts(t);
  // A loop over the t parts, not a region that assumes a team of t: OpenMP may give fewer threads.
#pragma omp parallel for num_threads(t) schedule(static, 1)
  for (int id = 0; id < t; ++id) {
    const std::size_t b = n * id / t, e = n * (id + 1) / t;
    float lo0 = std::numeric_limits<float>::infinity(), lo1 = lo0, lo2 = lo0;
    float hi0 = -lo0, hi1 = -lo0, hi2 = -lo0;
    // Float partial sums over short blocks keep the inner loop vectorisable without losing precision.
    double s0 = 0, s1 = 0, s2 = 0;
    constexpr std::size_t kBlock = 1024;
    for (std::size_t i = b; i < e; i += kBlock) {
      const std::size_t stop = std::min(e, i + kBlock);
      float a0 = 0, a1 = 0, a2 = 0;
      for (std::size_t j = i; j < stop; ++j) {
        const float x = p[3 * j], y = p[3 * j + 1], z = p[3 * j + 2];
        lo0 = std::min(lo0, x); lo1 = std::min(lo1, y); lo2 = std::min(lo2, z);
        hi0 = std::max(hi0, x); hi1 = std::max(hi1, y); hi2 = std::max(hi2, z);
        a0 += x; a1 += y; a2 += z;
      }
      s0 += a0; s1 += a1; s2 += a2;
    }
    parts[id] = {{lo0, lo1, lo2}, {hi0, hi1, hi2}, {s0, s1, s2}};
  }
  for (int a = 0; a < 3; ++a) {
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    double sum = 0;
    for (const Part& q : parts) {
      lo = std::min(lo, q.lo[a]);
      hi = std::max(hi, q.hi[a]);
      sum += q.sum[a];
    }
    s.min[a] = lo;
    s.max[a] = hi;
    s.centroid[a] = sum / static_cast<double>(n);
  }
  return s;
}

}  // namespace cellmap::io
