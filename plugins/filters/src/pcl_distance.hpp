#pragma once
#include <Eigen/Core>

namespace cellmap::filters {

// FLANN's L2_Simple as PCL's k-d tree computes it: float differences, squares summed in float, x, y, z order.
// Neighbour sets equal PCL's only when this rounding is reproduced.
inline float flann_sq_dist(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  float r = 0.0f;
  float d = a.x() - b.x();
  r += d * d;
  d = a.y() - b.y();
  r += d * d;
  d = a.z() - b.z();
  r += d * d;
  return r;
}

// Squared distance from p to the axis-aligned box [lo, lo + size) in doubles, to skip cells that cannot hold a
// neighbour.
inline double box_sq_dist(const Eigen::Vector3f& p, const Eigen::Vector3d& lo, double size) {
  double s = 0;
  for (int a = 0; a < 3; ++a) {
    const double x = p[a];
    const double d = x < lo[a] ? lo[a] - x : (x > lo[a] + size ? x - lo[a] - size : 0.0);
    s += d * d;
  }
  return s;
}

}  // namespace cellmap::filters
