#include "coverage_level.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace cellmap::occupancy {

GridFrame grid_frame(const Eigen::Isometry3d* map_to_base, const ScanSet& scans, double head_height) {
  GridFrame f;
  const Eigen::Isometry3d to_base = map_to_base ? *map_to_base : Eigen::Isometry3d::Identity();
  Eigen::Vector3d up = (to_base.linear() * Eigen::Vector3d::UnitZ()).normalized();
  const double tilt = std::acos(std::clamp(up.z(), -1.0, 1.0)) * 180 / M_PI;
  if (tilt > kLevelDeg) {
    // The base's x laid level keeps the grid's sides the robot's; a robot on a wall whose x points up or down
    // lays its y instead.
    Eigen::Vector3d x = Eigen::Vector3d::UnitX() - up.x() * up;
    if (x.norm() < 0.5) x = Eigen::Vector3d::UnitY() - up.y() * up;
    x.normalize();
    f.turn.row(0) = x.transpose();
    f.turn.row(1) = up.cross(x).transpose();
    f.turn.row(2) = up.transpose();
    f.turn_deg = tilt;
  } else {
    up = Eigen::Vector3d::UnitZ();  // the base's own z stands for the map's up
  }
  std::vector<double> heights;
  heights.reserve(scans.scans.size());
  // A non-finite origin is left to the cast, which names its scan.
  for (const auto& s : scans.scans)
    if (const double h = up.dot(to_base * s.origin); std::isfinite(h)) heights.push_back(h);
  if (heights.empty()) {
    f.eye = head_height;
  } else {
    const auto mid = heights.begin() + static_cast<std::ptrdiff_t>(heights.size() / 2);
    std::nth_element(heights.begin(), mid, heights.end());
    f.eye = *mid;
  }
  f.floor = f.eye - head_height;
  return f;
}

}  // namespace cellmap::occupancy
