#include "range_scale.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cellmap/kit/kdtree.hpp"

namespace cellmap::robot {

namespace {

// A scan point within this of its nearest surface sample is on the robot: about the fit's inlier distance.
constexpr double kNear = 0.01;
// ... on a face the ray meets at more than 15 degrees (|cos| above cos 75 deg), and facing the frame: a point
// grazing a silhouette, or on the floor under a link's underside, is not where the sample's plane says.
constexpr double kMinFacing = 0.26;
// Points taken per scan at most, spread over it: more say nothing more about the robot's size.
constexpr std::size_t kPointsPerScan = 20000;
// Huber's threshold on the residuals (m): the frames' noise is 1-2 mm.
constexpr double kHuber = 0.003;
constexpr int kIterations = 5;

// Unknowns: the robot's small motion (translation, rotation), the inset along the normals, the scale.
using Vec8 = Eigen::Matrix<double, 8, 1>;
using Mat8 = Eigen::Matrix<double, 8, 8>;

struct Row {
  Vec8 j;
  double e = 0;
};

}  // namespace

RangeScale range_scale(const PointCloud& robot, const Eigen::Isometry3d& base_to_map, const ScanSet& scans,
                       int threads) {
  RangeScale out;
  if (robot.empty() || !robot.has_normals() || !scans.cloud) return out;
  std::vector<Eigen::Vector3f> posed(robot.size());
  std::vector<Eigen::Vector3d> normals(robot.size());
  for (std::size_t i = 0; i < robot.size(); ++i) {
    posed[i] = (base_to_map * robot.points[i].cast<double>()).cast<float>();
    normals[i] = (base_to_map.linear() * robot.normals[i].cast<double>()).normalized();
  }
  const kit::KdTree tree(posed);
  const auto& pts = scans.cloud->points;
  std::vector<std::vector<Row>> per_scan(scans.scans.size());
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 2)
  for (std::size_t s = 0; s < scans.scans.size(); ++s) {
    const auto& scan = scans.scans[s];
    if (scan.begin > scan.end || scan.end > pts.size()) continue;  // see_through, run first, has refused it
    const std::size_t n = scan.end - scan.begin;
    const std::size_t stride = std::max<std::size_t>(1, (n + kPointsPerScan - 1) / kPointsPerScan);
    for (std::size_t i = scan.begin; i < scan.end; i += stride) {
      if (!pts[i].allFinite()) continue;
      const kit::KdTree::Hit hit = tree.nearest(pts[i], static_cast<float>(kNear * kNear));
      if (hit.index < 0) continue;
      const Eigen::Vector3d p = pts[i].cast<double>(), m = posed[hit.index].cast<double>();
      const Eigen::Vector3d& nrm = normals[hit.index];
      const Eigen::Vector3d ray = p - scan.origin;
      const double range = ray.norm();
      if (!(range > 0) || ray.dot(nrm) / range > -kMinFacing) continue;
      Row r;
      r.e = nrm.dot(p - m);
      r.j << nrm, m.cross(nrm), 1.0, nrm.dot(ray);
      per_scan[s].push_back(r);
    }
  }
  std::vector<Row> rows;
  for (auto& v : per_scan) rows.insert(rows.end(), v.begin(), v.end());
  out.points = rows.size();
  if (rows.size() < 100) return out;
  // e = J x + noise, x the unknowns; iteratively reweighted for Huber's loss.
  Vec8 x = Vec8::Zero();
  Mat8 H;
  for (int it = 0; it < kIterations; ++it) {
    H.setZero();
    Vec8 g = Vec8::Zero();
    for (const Row& r : rows) {
      const double res = r.e - r.j.dot(x);
      const double w = std::abs(res) <= kHuber ? 1.0 : kHuber / std::abs(res);
      H.selfadjointView<Eigen::Lower>().rankUpdate(r.j, w);
      g += w * r.e * r.j;
    }
    H = H.selfadjointView<Eigen::Lower>();
    x = H.ldlt().solve(g);
  }
  double sum = 0, weights = 0;
  for (const Row& r : rows) {
    const double res = r.e - r.j.dot(x);
    const double w = std::abs(res) <= kHuber ? 1.0 : kHuber / std::abs(res);
    sum += w * res * res;
    weights += w;
  }
  const double variance = sum / std::max(1.0, weights - 8);
  const Mat8 cov = H.ldlt().solve(Mat8::Identity()) * variance;
  out.scale = x[7];
  out.sigma = cov(7, 7) > 0 ? std::sqrt(cov(7, 7)) : -1;
  return out;
}

}  // namespace cellmap::robot
