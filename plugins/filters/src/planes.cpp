#include "planes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <omp.h>

namespace cellmap::filters {
namespace {

struct Hypothesis {
  Eigen::Vector4f c;
  std::int64_t score = -1;
};

// The scoring loop runs over a structure of arrays so the compiler vectorises it.
struct Sample {
  std::vector<float> x, y, z;
  std::size_t count(const Eigen::Vector4f& c, float t) const {
    std::size_t k = 0;
    const std::size_t n = x.size();
    for (std::size_t i = 0; i < n; ++i) k += std::fabs(c[0] * x[i] + c[1] * y[i] + c[2] * z[i] + c[3]) <= t;
    return k;
  }
};

bool plane_through(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c, Eigen::Vector4f& out) {
  const Eigen::Vector3f n = (b - a).cross(c - a);
  const float len = n.norm();
  const float scale = std::max((b - a).squaredNorm(), (c - a).squaredNorm());
  if (!(len > 1e-6f * scale) || !(len > 0)) return false;  // collinear or repeated points
  out.head<3>() = n / len;
  out[3] = -out.head<3>().dot(a);
  return true;
}

// Least-squares plane (centroid, smallest principal axis) of the points at idx, in double.
Eigen::Vector4d fit_plane(const std::vector<Eigen::Vector3f>& pts, const std::vector<std::uint32_t>& idx, int threads) {
  const Eigen::Vector3d ref = pts[idx[0]].cast<double>();
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Matrix3d ss = Eigen::Matrix3d::Zero();
#pragma omp parallel num_threads(threads)
  {
    Eigen::Vector3d ls = Eigen::Vector3d::Zero();
    Eigen::Matrix3d lss = Eigen::Matrix3d::Zero();
#pragma omp for schedule(static) nowait
    for (std::size_t i = 0; i < idx.size(); ++i) {
      const Eigen::Vector3d d = pts[idx[i]].cast<double>() - ref;
      ls += d;
      lss.noalias() += d * d.transpose();
    }
#pragma omp critical
    {
      s += ls;
      ss += lss;
    }
  }
  const double m = static_cast<double>(idx.size());
  const Eigen::Vector3d c = s / m;
  const Eigen::Matrix3d cov = ss / m - c * c.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d n = es.eigenvectors().col(0).normalized();
  Eigen::Vector4d out;
  out.head<3>() = n;
  out[3] = -n.dot(ref + c);
  return out;
}

std::vector<std::uint32_t> within(const std::vector<Eigen::Vector3f>& pts, const std::vector<std::uint32_t>& among,
                                  const Eigen::Vector4d& c, double t, int threads) {
  const Eigen::Vector4f cf = c.cast<float>();
  std::vector<std::uint8_t> in(among.size());
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < among.size(); ++i) {
    const auto& p = pts[among[i]];
    in[i] = std::fabs(cf[0] * p.x() + cf[1] * p.y() + cf[2] * p.z() + cf[3]) <= t;
  }
  std::vector<std::uint32_t> out;
  for (std::size_t i = 0; i < among.size(); ++i)
    if (in[i]) out.push_back(among[i]);
  return out;
}

void orient(Eigen::Vector4d& c) {
  const bool flip = std::abs(c[3]) > 1e-3 ? c[3] < 0 : c[2] < 0;
  if (flip) c = -c;
}

}  // namespace

std::vector<Plane> detect_planes(const std::vector<Eigen::Vector3f>& pts, const PlanesOptions& o,
                                 std::vector<std::int32_t>* labels) {
  if (!(o.distance > 0)) throw Error(fmt::format("plane distance threshold {} is not positive", o.distance));
  const int threads = std::max(1, o.threads);
  const float t = static_cast<float>(o.distance);
  if (labels) labels->assign(pts.size(), -1);
  std::vector<std::uint32_t> remaining(pts.size());
  std::iota(remaining.begin(), remaining.end(), 0u);
  std::mt19937_64 rng(o.seed);
  std::vector<Plane> planes;
  const std::size_t floor_inliers = std::max<std::size_t>(3, o.min_inliers);
  for (int pi = 0; pi < o.max_planes && remaining.size() >= floor_inliers; ++pi) {
    const std::size_t m = remaining.size();
    std::uniform_int_distribution<std::size_t> pick(0, m - 1);
    Sample sample;
    const std::size_t ns = std::min(m, std::max<std::size_t>(o.sample, 1000));
    for (std::size_t i = 0; i < ns; ++i) {
      const auto& p = pts[remaining[ns == m ? i : pick(rng)]];
      sample.x.push_back(p.x());
      sample.y.push_back(p.y());
      sample.z.push_back(p.z());
    }
    std::vector<Hypothesis> hyp;
    hyp.reserve(o.iterations);
    std::int64_t best = -1;
    double k_needed = o.iterations;
    const double log_p = std::log(1.0 - o.probability);
    constexpr int kBatch = 32;
    while (static_cast<double>(hyp.size()) < std::min<double>(o.iterations, k_needed)) {
      const std::size_t first = hyp.size();
      const std::size_t count = std::min<std::size_t>(kBatch, o.iterations - first);
      for (std::size_t b = 0; b < count; ++b) {
        Hypothesis h;
        const auto i0 = pick(rng), i1 = pick(rng), i2 = pick(rng);
        if (i0 != i1 && i1 != i2 && i0 != i2 && plane_through(pts[remaining[i0]], pts[remaining[i1]], pts[remaining[i2]], h.c))
          h.score = 0;
        hyp.push_back(h);
      }
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
      for (std::size_t b = first; b < first + count; ++b)
        if (hyp[b].score == 0) hyp[b].score = static_cast<std::int64_t>(sample.count(hyp[b].c, t));
      for (std::size_t b = first; b < first + count; ++b)
        if (hyp[b].score > best) {
          best = hyp[b].score;
          const double w = static_cast<double>(best) / static_cast<double>(ns);
          const double no_outliers = std::clamp(1.0 - w * w * w, 1e-16, 1.0 - 1e-16);
          k_needed = log_p / std::log(no_outliers);
        }
    }
    if (best <= 0) break;
    // The sample ranks the hypotheses; the full set decides among the best few.
    constexpr std::size_t kFinal = 8;
    std::sort(hyp.begin(), hyp.end(), [](const Hypothesis& a, const Hypothesis& b) { return a.score > b.score; });
    const std::size_t nf = std::min(kFinal, hyp.size());
    std::vector<std::size_t> full(nf, 0);
#pragma omp parallel num_threads(threads)
    {
      std::vector<std::size_t> local(nf, 0);
#pragma omp for schedule(static) nowait
      for (std::size_t i = 0; i < m; ++i) {
        const auto& p = pts[remaining[i]];
        for (std::size_t h = 0; h < nf; ++h) {
          const auto& c = hyp[h].c;
          local[h] += std::fabs(c[0] * p.x() + c[1] * p.y() + c[2] * p.z() + c[3]) <= t;
        }
      }
#pragma omp critical
      for (std::size_t h = 0; h < nf; ++h) full[h] += local[h];
    }
    const std::size_t win = static_cast<std::size_t>(std::max_element(full.begin(), full.end()) - full.begin());
    auto inliers = within(pts, remaining, hyp[win].c.cast<double>(), o.distance, threads);
    if (inliers.size() < floor_inliers) break;
    Eigen::Vector4d coeff = fit_plane(pts, inliers, threads);
    inliers = within(pts, remaining, coeff, o.distance, threads);
    if (inliers.size() < floor_inliers) break;
    orient(coeff);
    const auto id = static_cast<std::int32_t>(planes.size());
    planes.push_back({coeff, inliers.size()});
    std::vector<std::uint8_t> taken(pts.size(), 0);
    for (auto i : inliers) {
      taken[i] = 1;
      if (labels) (*labels)[i] = id;
    }
    remaining.erase(std::remove_if(remaining.begin(), remaining.end(), [&](std::uint32_t i) { return taken[i] != 0; }),
                    remaining.end());
  }
  // Later planes can outgrow earlier ones only marginally; the report lists them by size all the same.
  std::vector<std::int32_t> rank(planes.size());
  std::vector<std::size_t> perm(planes.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::stable_sort(perm.begin(), perm.end(), [&](std::size_t a, std::size_t b) { return planes[a].inliers > planes[b].inliers; });
  std::vector<Plane> sorted;
  for (std::size_t r = 0; r < perm.size(); ++r) {
    sorted.push_back(planes[perm[r]]);
    rank[perm[r]] = static_cast<std::int32_t>(r);
  }
  if (labels)
    for (auto& l : *labels)
      if (l >= 0) l = rank[l];
  return sorted;
}

std::size_t project_onto_planes(PointCloud& cloud, const std::vector<Plane>& planes, double project_distance) {
  if (planes.empty() || !(project_distance > 0)) return 0;
  std::size_t moved = 0;
  for (auto& p : cloud.points) {
    const Eigen::Vector3d q = p.cast<double>();
    double best = project_distance;
    int which = -1;
    for (std::size_t i = 0; i < planes.size(); ++i) {
      const double d = std::abs(planes[i].coefficients.head<3>().dot(q) + planes[i].coefficients[3]);
      if (d <= best) { best = d; which = static_cast<int>(i); }
    }
    if (which < 0) continue;
    const auto& c = planes[which].coefficients;
    p = (q - (c.head<3>().dot(q) + c[3]) * c.head<3>()).cast<float>();
    ++moved;
  }
  return moved;
}

}  // namespace cellmap::filters
