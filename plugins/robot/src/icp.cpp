#include "icp.hpp"

#include <omp.h>

#include <cmath>

namespace cellmap::robot {

namespace {
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

// Rotation from a rotation vector, exact (small-angle updates still add up over many iterations).
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w) {
  const double a = w.norm();
  if (a < 1e-12) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}
}  // namespace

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
  const int n = static_cast<int>(source.size());
  const double wp = opt.point_weight;

  for (int it = 0; it < opt.max_iterations; ++it) {
    const Eigen::Matrix3f R = res.base_from_map.linear().cast<float>();
    const Eigen::Vector3f t = res.base_from_map.translation().cast<float>();
    const float d2 = static_cast<float>(dmax * dmax);
    const double sigma2 = (dmax / 3) * (dmax / 3);
    Mat6 H = Mat6::Zero();
    Vec6 g = Vec6::Zero();
    std::size_t used = 0;
    // Small sets run serially: a barrier per iteration costs more than it saves on a busy machine.
#pragma omp parallel num_threads(opt.threads) if (n > 20000)
    {
      Mat6 Hl = Mat6::Zero();
      Vec6 gl = Vec6::Zero();
      std::size_t ul = 0;
#pragma omp for schedule(static) nowait
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3f x = R * source[i] + t;
        const auto hit = model.tree.nearest(x, d2);
        if (hit.index < 0) continue;
        const Eigen::Vector3d xd = x.cast<double>();
        const Eigen::Vector3d q = mp[hit.index].cast<double>();
        const Eigen::Vector3d nn = mn[hit.index].cast<double>();
        const Eigen::Vector3d e = xd - q;
        const double r = nn.dot(e);
        // Cauchy weight on the full error: far pairs (mostly clutter) count little, near ones fully.
        const double w = 1.0 / (1.0 + e.squaredNorm() / sigma2);
        Vec6 J;
        J.head<3>() = xd.cross(nn);
        J.tail<3>() = nn;
        Hl.noalias() += w * J * J.transpose();
        gl.noalias() += w * r * J;
        // Point-to-point part: d(x + w×x + v)/d[w v] = [-[x]x, I].
        if (wp > 0) {
          Eigen::Matrix<double, 3, 6> Jp;
          Jp.leftCols<3>() << 0, xd.z(), -xd.y(), -xd.z(), 0, xd.x(), xd.y(), -xd.x(), 0;
          Jp.rightCols<3>().setIdentity();
          Hl.noalias() += (w * wp) * Jp.transpose() * Jp;
          gl.noalias() += (w * wp) * Jp.transpose() * e;
        }
        ++ul;
      }
#pragma omp critical
      {
        H += Hl;
        g += gl;
        used += ul;
      }
    }
    res.iterations = it + 1;
    res.correspondences = used;
    if (used < 6) break;

    Vec6 delta = Vec6::Zero();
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
      Mat6 Hd = H;
      Hd.diagonal().array() += damp;
      delta = Hd.ldlt().solve(-g);
    }
    if (!delta.allFinite()) break;
    Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
    step.linear() = exp_so3(delta.head<3>());
    step.translation() = delta.tail<3>();
    res.base_from_map = step * res.base_from_map;

    const bool annealed = it + 1 >= opt.anneal_iterations;
    if (!annealed) dmax *= ratio;
    else dmax = opt.max_distance_end;
    if (annealed && delta.head<3>().norm() < 1e-5 && delta.tail<3>().norm() < 1e-5) break;
  }
  return res;
}

}  // namespace cellmap::robot
