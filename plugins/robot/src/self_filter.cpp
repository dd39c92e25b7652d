#include "self_filter.hpp"

#include "icp.hpp"
#include "cellmap/kit/robot_shapes.hpp"

namespace cellmap::robot {

std::vector<char> keep_far_from_cloud(const PointCloud& map, const PointCloud& robot_cloud,
                                      const Eigen::Isometry3d& base_from_map, double distance, int threads) {
  const KdTree tree(robot_cloud.points);
  const Eigen::Isometry3f T = base_from_map.cast<float>();
  const float d2 = static_cast<float>(distance * distance);
  std::vector<char> keep(map.size(), 1);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (long i = 0; i < static_cast<long>(map.size()); ++i)
    keep[i] = tree.nearest(T * map.points[i], d2).index < 0;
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

PointCloud apply_keep(const PointCloud& map, const std::vector<char>& keep) {
  PointCloud out;
  out.frame = map.frame;
  for (std::size_t i = 0; i < map.size(); ++i) {
    if (!keep[i]) continue;
    out.points.push_back(map.points[i]);
    if (map.has_normals()) out.normals.push_back(map.normals[i]);
    if (map.has_colors()) out.colors.push_back(map.colors[i]);
  }
  return out;
}

}  // namespace cellmap::robot
