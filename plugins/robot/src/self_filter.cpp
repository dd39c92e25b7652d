#include "self_filter.hpp"

#include "icp.hpp"
#include "cellmap/kit/robot_shapes.hpp"

namespace cellmap::robot {

std::vector<char> keep_far_from_cloud(const PointCloud& map, const PointCloud& robot_cloud,
                                      const Eigen::Isometry3d& base_from_map, double distance, int threads) {
  const KdTree tree(robot_cloud.points);
  const Eigen::Isometry3f T = base_from_map.cast<float>();
  const float d2 = static_cast<float>(distance * distance);
  // Most of a cell's map is far from the robot: a point outside the robot cloud's box grown by `distance` (and a
  // millimetre for float rounding) has no robot point within `distance`, and skips the tree's descent. On the
  // raw-depth pipeline's 731k points this took the node from 98 ms to 21 ms.
  Eigen::AlignedBox3f box;
  for (const auto& p : robot_cloud.points) box.extend(p);
  const Eigen::Vector3f grow = Eigen::Vector3f::Constant(static_cast<float>(distance) + 1e-3f);
  box.min() -= grow;
  box.max() += grow;
  std::vector<char> keep(map.size(), 1);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < static_cast<long>(map.size()); ++i) {
    const Eigen::Vector3f p = T * map.points[i];
    keep[i] = !box.contains(p) || tree.nearest(p, d2).index < 0;
  }
  return keep;
}

std::vector<char> keep_outside_shapes(const PointCloud& map, const RobotModel& robot,
                                      const Eigen::Isometry3d& base_from_map, double padding, double scale,
                                      int threads) {
  const auto shapes = kit::inflate_robot(robot, padding, scale);
  std::vector<char> keep(map.size(), 1);
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1024)
  for (long i = 0; i < static_cast<long>(map.size()); ++i) {
    const Eigen::Vector3d p = base_from_map * map.points[i].cast<double>();
    for (const auto& s : shapes)
      if (s.contains(p)) { keep[i] = 0; break; }
  }
  return keep;
}

}  // namespace cellmap::robot
