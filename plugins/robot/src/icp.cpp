#include "icp.hpp"

#include "cellmap/kit/icp.hpp"

#include <cmath>

namespace cellmap::robot {

CoarseResult coarse_icp(const std::vector<Eigen::Vector3f>& source, const ModelIndex& model,
                        const Eigen::Isometry3d& init, const CoarseOptions& opt) {
  CoarseResult res;
  res.base_from_map = init;
  const auto& mp = *model.points;
  const auto& mn = *model.normals;
  const double ratio = opt.anneal_iterations > 0
                           ? std::pow(opt.max_distance_end / opt.max_distance_start, 1.0 / opt.anneal_iterations)
                           : 1.0;
  double dmax = opt.max_distance_start;
  const auto n = static_cast<std::int64_t>(source.size());
  const double wp = opt.point_weight;

  for (int it = 0; it < opt.max_iterations; ++it) {
    const Eigen::Matrix3f R = res.base_from_map.linear().cast<float>();
    const Eigen::Vector3f t = res.base_from_map.translation().cast<float>();
    const float d2 = static_cast<float>(dmax * dmax);
    const double sigma2 = (dmax / 3) * (dmax / 3);
    // Small sets run serially: a barrier per iteration costs more than it saves on a busy machine.
    const int threads = n > 20000 ? opt.threads : 1;
    const kit::NormalEquations ne = kit::accumulate(n, threads, [&](std::int64_t i, kit::NormalEquations& acc) {
      const Eigen::Vector3f x = R * source[i] + t;
      const auto hit = model.tree.nearest(x, d2);
      if (hit.index < 0) return;
      const Eigen::Vector3d xd = x.cast<double>();
      const Eigen::Vector3d nn = mn[hit.index].cast<double>();
      const Eigen::Vector3d e = xd - mp[hit.index].cast<double>();
      // Cauchy weight on the full error: far pairs (mostly clutter) count little, near ones fully.
      const double w = 1.0 / (1.0 + e.squaredNorm() / sigma2);
      acc.add_plane(xd, nn, nn.dot(e), w);
      if (wp > 0) acc.add_point(xd, e, w * wp);
    });
    const kit::Mat6& H = ne.H;
    const kit::Vec6& g = ne.g;
    const std::size_t used = ne.pairs;
    res.iterations = it + 1;
    res.correspondences = used;
    if (used < 6) break;

    kit::Vec6 delta = kit::Vec6::Zero();
    // A little damping keeps directions the visible geometry does not constrain from running away.
    const double damp = 1e-6 * H.trace() + 1e-12;
    if (opt.upright) {
      // Unknowns: yaw (about the base z axis), x, y and (unless the support fixed it) z.
      const int m = opt.fix_height ? 3 : 4;
      Eigen::Matrix4d H4 = Eigen::Matrix4d::Identity();
      Eigen::Vector4d g4 = Eigen::Vector4d::Zero();
      const int idx[4] = {2, 3, 4, 5};
      for (int a = 0; a < m; ++a) {
        g4[a] = g[idx[a]];
        for (int b = 0; b < m; ++b) H4(a, b) = H(idx[a], idx[b]);
      }
      H4.diagonal().head(m).array() += damp;
      const Eigen::Vector4d d4 = H4.ldlt().solve(-g4);
      for (int a = 0; a < m; ++a) delta[idx[a]] = d4[a];
    } else {
      kit::Mat6 Hd = H;
      Hd.diagonal().array() += damp;
      delta = Hd.ldlt().solve(-g);
    }
    if (!delta.allFinite()) break;
    res.base_from_map = kit::step_transform(delta) * res.base_from_map;

    const bool annealed = it + 1 >= opt.anneal_iterations;
    if (!annealed) dmax *= ratio;
    else dmax = opt.max_distance_end;
    if (annealed && delta.head<3>().norm() < 1e-5 && delta.tail<3>().norm() < 1e-5) break;
  }
  return res;
}

}  // namespace cellmap::robot
