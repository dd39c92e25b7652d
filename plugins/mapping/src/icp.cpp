#include "icp.hpp"

#include "cellmap/kit/icp.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace cellmap::mapping {

IcpResult point_to_plane_icp(const std::vector<Eigen::Vector3f>& source, const Eigen::Isometry3d& initial,
                             const VoxelMap& map, const IcpOptions& o, int threads) {
  IcpResult r;
  r.pose = initial;
  const auto n = static_cast<std::int64_t>(source.size());
  Eigen::Isometry3d T = initial;
  for (int it = 0; it < o.iterations; ++it) {
    kit::NormalEquations total = kit::accumulate(n, threads, [&](std::int64_t i, kit::NormalEquations& acc) {
      Eigen::Vector3d c, nrm;
      const Eigen::Vector3d q = T * source[i].cast<double>();
      if (!map.nearest(q, o.max_distance, c, nrm)) return;
      const double res = nrm.dot(q - c);
      acc.add_plane(q, nrm, res, std::abs(res) <= o.huber ? 1.0 : o.huber / std::abs(res));
    });
    r.correspondences = total.pairs;
    r.iterations = it + 1;
    if (total.pairs < o.min_correspondences) {
      if (it == 0) return r;  // nothing to register against: keep the device pose
      break;
    }
    total.H.diagonal().array() += 1e-9;
    const kit::Vec6 x = total.H.ldlt().solve(-total.g);
    if (!x.allFinite()) break;
    T = kit::step_transform(x) * T;
    r.registered = true;
    if (x.head<3>().norm() < 1e-6 && x.tail<3>().norm() < 1e-6) break;
  }
  if (r.registered) r.pose = T;
  return r;
}

}  // namespace cellmap::mapping
