#pragma once
// The Gauss-Newton core both ICPs share (mapping's frame-to-map, robot's map-to-model): the 6x6 normal
// equations of a small motion [w t] (rotation vector, translation; x moves to x + w x x + t), summed so that
// the result does not depend on the thread count.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cstdint>
#include <vector>

namespace cellmap::kit {

using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

struct NormalEquations {
  Mat6 H = Mat6::Zero();
  Vec6 g = Vec6::Zero();
  std::size_t pairs = 0;

  // A point-to-plane pair: x (moved by the current estimate), the target's unit normal n, the signed distance
  // r = n.(x - target) and a robust weight. n.(w x x) = w.(x x n), so the Jacobian is [x x n, n].
  void add_plane(const Eigen::Vector3d& x, const Eigen::Vector3d& n, double r, double weight) {
    Vec6 J;
    J << x.cross(n), n;
    H.noalias() += weight * J * J.transpose();
    g.noalias() += weight * r * J;
    ++pairs;
  }
  // The point-to-point part of the same pair (e = x - target): d(x + w x x + t)/d[w t] = [-[x]x, I].
  void add_point(const Eigen::Vector3d& x, const Eigen::Vector3d& e, double weight) {
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>() << 0, x.z(), -x.y(), -x.z(), 0, x.x(), x.y(), -x.x(), 0;
    J.rightCols<3>().setIdentity();
    H.noalias() += weight * J.transpose() * J;
    g.noalias() += weight * J.transpose() * e;
  }
  NormalEquations& operator+=(const NormalEquations& o) {
    H += o.H;
    g += o.g;
    pairs += o.pairs;
    return *this;
  }
};

// Points per partial sum. Fixed, so the blocks, and the order they are added in, are the same for any thread
// count: the sum is the same to the bit with 1 thread or 16.
constexpr std::int64_t kIcpBlock = 256;

// Calls per_point(i, partial) for every i in [0, n), with `threads` OpenMP threads (when the caller is compiled
// with OpenMP), and returns the partial sums added in block order.
template <class PerPoint>
NormalEquations accumulate(std::int64_t n, int threads, PerPoint&& per_point) {
  const std::int64_t blocks = (n + kIcpBlock - 1) / kIcpBlock;
  std::vector<NormalEquations> partial(static_cast<std::size_t>(blocks));
#pragma omp parallel for num_threads(threads) schedule(static) if (threads > 1 && blocks > 1)
  for (std::int64_t b = 0; b < blocks; ++b) {
    NormalEquations acc;
    for (std::int64_t i = b * kIcpBlock, e = std::min(n, (b + 1) * kIcpBlock); i < e; ++i) per_point(i, acc);
    partial[static_cast<std::size_t>(b)] = acc;
  }
  NormalEquations total;
  for (const auto& p : partial) total += p;
  return total;
}

// Rotation from a rotation vector, exact (small-angle updates still add up over many iterations).
Eigen::Matrix3d exp_so3(const Eigen::Vector3d& w);
// The rigid motion of a solved step [w t].
Eigen::Isometry3d step_transform(const Vec6& x);

}  // namespace cellmap::kit
