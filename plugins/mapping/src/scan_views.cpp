#include "scan_views.hpp"

#include <cmath>

#include "cellmap/error.hpp"

namespace cellmap::mapping {

namespace {
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
}  // namespace

ScanViews::ScanViews(double cell, double angle_deg) : cell_(cell), bin_(angle_deg * kRadiansPerDegree) {
  if (!(cell > 0) || !(angle_deg > 0)) throw Error("ScanViews: the cell and the angle must be positive");
}

std::size_t ScanViews::Hash::operator()(const Key& k) const {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::int32_t v : k) h = (h ^ static_cast<std::uint32_t>(v)) * 0x100000001b3ull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

bool ScanViews::fresh(const Eigen::Isometry3d& camera_to_world, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d o = camera_to_world.translation() / cell_;
  const Eigen::Vector3d d = camera_to_world.linear() * axis;
  // The direction binned on the face of the cube it points through: bins of about the same angle everywhere,
  // with no pole, whichever way the world's up is.
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(d[i]) > std::abs(d[k])) k = i;
  const double m = std::abs(d[k]);
  if (!o.allFinite() || !(m > 0)) return true;  // no bin to share: the fuser has refused such a pose already
  const double u = d[(k + 1) % 3] / m, v = d[(k + 2) % 3] / m;
  const Key key{static_cast<std::int32_t>(std::floor(o.x())), static_cast<std::int32_t>(std::floor(o.y())),
                static_cast<std::int32_t>(std::floor(o.z())), 2 * k + (d[k] < 0 ? 1 : 0),
                static_cast<std::int32_t>(std::floor(std::atan(u) / bin_)),
                static_cast<std::int32_t>(std::floor(std::atan(v) / bin_))};
  return seen_.insert(key).second;
}

bool ScanViews::fresh(const Eigen::Isometry3d& camera_to_world, const DepthSequence& seq) {
  if (!axis_) axis_ = view_axis(seq);
  return fresh(camera_to_world, *axis_);
}

Eigen::Vector3d view_axis(const DepthSequence& seq) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& r : seq.rays)
    if (r.allFinite() && r.squaredNorm() > 0) sum += r.cast<double>().normalized();
  if (!(sum.norm() > 0)) throw Error("depth sequence: no ray to take the sensor's view direction from");
  return sum.normalized();
}

}  // namespace cellmap::mapping
