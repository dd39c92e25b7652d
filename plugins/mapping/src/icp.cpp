#include "icp.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace cellmap::mapping {

namespace {

struct Normal6 {
  Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  std::size_t n = 0;
};

constexpr std::int64_t kBlock = 256;

}  // namespace

IcpResult point_to_plane_icp(const std::vector<Eigen::Vector3f>& source, const Eigen::Isometry3d& initial,
                             const VoxelMap& map, const IcpOptions& o, int threads) {
  IcpResult r;
  r.pose = initial;
  const std::int64_t n = static_cast<std::int64_t>(source.size());
  const std::int64_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<Normal6> partial(static_cast<std::size_t>(blocks));
  Eigen::Isometry3d T = initial;
  for (int it = 0; it < o.iterations; ++it) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::int64_t b = 0; b < blocks; ++b) {
      Normal6 acc;
      Eigen::Vector3d c, nrm;
      for (std::int64_t i = b * kBlock; i < std::min(n, (b + 1) * kBlock); ++i) {
        const Eigen::Vector3d q = T * source[i].cast<double>();
        if (!map.nearest(q, o.max_distance, c, nrm)) continue;
        const double res = nrm.dot(q - c);
        // Linearised about T: a small rotation w and shift t move q by w x q + t; n.(w x q) = w.(q x n).
        Eigen::Matrix<double, 6, 1> J;
        J << q.cross(nrm), nrm;
        const double w = std::abs(res) <= o.huber ? 1.0 : o.huber / std::abs(res);
        acc.H.noalias() += w * J * J.transpose();
        acc.g.noalias() += w * res * J;
        ++acc.n;
      }
      partial[static_cast<std::size_t>(b)] = acc;
    }
    Normal6 total;
    for (const auto& p : partial) {
      total.H += p.H;
      total.g += p.g;
      total.n += p.n;
    }
    r.correspondences = total.n;
    r.iterations = it + 1;
    if (total.n < o.min_correspondences) {
      if (it == 0) return r;  // nothing to register against: keep the device pose
      break;
    }
    total.H.diagonal().array() += 1e-9;
    const Eigen::Matrix<double, 6, 1> x = total.H.ldlt().solve(-total.g);
    if (!x.allFinite()) break;
    const Eigen::Vector3d w = x.head<3>();
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    if (w.norm() > 0) step.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    step.translation() = x.tail<3>();
    T = step * T;
    r.registered = true;
    if (w.norm() < 1e-6 && x.tail<3>().norm() < 1e-6) break;
  }
  if (r.registered) r.pose = T;
  return r;
}

}  // namespace cellmap::mapping
