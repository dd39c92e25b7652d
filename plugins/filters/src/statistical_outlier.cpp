#include "statistical_outlier.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "cell_grid.hpp"
#include "pcl_distance.hpp"

namespace cellmap::filters {
namespace {

// A cell size giving about (k+1)/2 points per occupied cell, so the k nearest mostly lie in the 27 cells around.
std::unique_ptr<CellGrid> density_grid(const std::vector<Eigen::Vector3f>& pts, int k, int threads) {
  Eigen::Vector3f lo = pts[0], hi = pts[0];
  for (const auto& p : pts) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  const Eigen::Vector3d ext = (hi - lo).cast<double>().cwiseMax(1e-6);
  const double target = std::max(2.0, (k + 1) / 2.0);
  double s = std::cbrt(ext.prod() / static_cast<double>(pts.size()) * target);
  s = std::max(s, ext.maxCoeff() * 1e-6);
  std::unique_ptr<CellGrid> g;
  for (int round = 0; round < 5; ++round) {
    g = std::make_unique<CellGrid>(pts, s, threads);
    const double avg = static_cast<double>(pts.size()) / static_cast<double>(g->cells());
    if (avg > target * 0.5 && avg < target * 2) break;
    // Surfaces fill cells in proportion to their area: the square root corrects a surface cloud in one step.
    s *= std::clamp(std::sqrt(target / avg), 0.25, 4.0);
  }
  return g;
}

}  // namespace

StatisticalOutlierResult statistical_outlier(const std::vector<Eigen::Vector3f>& points,
                                             const StatisticalOutlierOptions& o) {
  const std::size_t n = points.size();
  if (o.mean_k < 1) throw Error(fmt::format("mean_k {} is below 1", o.mean_k));
  const std::size_t want = static_cast<std::size_t>(o.mean_k) + 1;  // the query point is its own first neighbour
  if (n < want) throw Error(fmt::format("statistical outlier removal with mean_k {} needs at least {} points, got {}",
                                        o.mean_k, want, n));
  const int threads = std::max(1, o.threads);
  auto grid = density_grid(points, o.mean_k, threads);
  const auto& s = grid->sorted();
  const auto& order = grid->order();
  const double cell = grid->cell();
  StatisticalOutlierResult r;
  r.mean_distance.assign(n, 0.0f);

#pragma omp parallel num_threads(threads)
  {
    std::vector<float> d2;
#pragma omp for schedule(dynamic, 64)
    for (std::size_t c = 0; c < grid->cells(); ++c) {
      const auto k = grid->coords_of_cell(c);
      for (std::uint32_t j = grid->begin(c); j < grid->end(c); ++j) {
        const Eigen::Vector3f& p = s[j];
        d2.clear();
        for (std::int64_t R = 0;; ++R) {
          const double span = 2.0 * R + 1;
          if (span * span * span > static_cast<double>(grid->cells())) {
            // Far from everything: a scan of all points is cheaper than more shells.
            d2.clear();
            for (const auto& q : s) d2.push_back(flann_sq_dist(p, q));
            std::nth_element(d2.begin(), d2.begin() + (want - 1), d2.end());
            break;
          }
          for (std::int64_t dz = -R; dz <= R; ++dz)
            for (std::int64_t dy = -R; dy <= R; ++dy)
              for (std::int64_t dx = -R; dx <= R; ++dx) {
                if (std::max({std::abs(dx), std::abs(dy), std::abs(dz)}) != R) continue;
                const auto id = grid->find({k[0] + dx, k[1] + dy, k[2] + dz});
                if (id < 0) continue;
                for (std::uint32_t q = grid->begin(id), e = grid->end(id); q < e; ++q) d2.push_back(flann_sq_dist(p, s[q]));
              }
          if (d2.size() < want) continue;
          std::nth_element(d2.begin(), d2.begin() + (want - 1), d2.end());
          // Every point not yet seen lies outside the (2R+1)^3 block of cells around p.
          double face = INFINITY;
          for (int a = 0; a < 3; ++a)
            face = std::min({face, p[a] - grid->corner(a, k[a] - R), grid->corner(a, k[a] + R + 1) - p[a]});
          if (face > 0 && d2[want - 1] < face * face * (1.0 - 1e-5)) break;
        }
        std::sort(d2.begin(), d2.begin() + want);
        double sum = 0;
        for (std::size_t i = 1; i < want; ++i) sum += std::sqrt(static_cast<double>(d2[i]));
        r.mean_distance[order[j]] = static_cast<float>(sum / o.mean_k);
      }
    }
  }
  // PCL's statistics, in its arithmetic (the square of each float mean taken in float).
  double sum = 0, sq = 0;
  for (float d : r.mean_distance) {
    sum += d;
    sq += d * d;
  }
  const double nn = static_cast<double>(n);
  const double mean = sum / nn;
  const double var = n > 1 ? (sq - sum * sum / nn) / (nn - 1) : 0.0;
  r.threshold = mean + o.std_mul * std::sqrt(std::max(0.0, var));
  r.keep.resize(n);
  for (std::size_t i = 0; i < n; ++i) r.keep[i] = !(r.mean_distance[i] > r.threshold);
  return r;
}

}  // namespace cellmap::filters
