#pragma once
// Header-only, so the kit itself does not link OctoMap: include it where OctoMap is linked (robot.clear_self,
// eval.voxels).
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <vector>

#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::kit {

// Occupied voxels (at the tree's finest resolution, pruned leaves split) that meet the robot's shapes grown by
// `padding`. Each voxel is tested at samples³ points spread over it, corners and faces included. `conservative`
// grows the shapes by a further half diagonal of the sample spacing, so every voxel that meets the grown shapes
// anywhere is found (and a few that come within that distance); without it the count is what the samples see.
inline std::vector<octomap::OcTreeKey> voxels_in_robot(const octomap::OcTree& tree, const RobotModel& robot,
                                                       double padding, int samples, bool conservative) {
  const double res = tree.getResolution();
  const int n = std::max(2, samples);
  const double spacing = res / (n - 1);
  const double grow = padding + (conservative ? spacing * std::sqrt(3.0) / 2 : 0.0);
  const auto shapes = inflate_robot(robot, grow, 1.0);
  Eigen::AlignedBox3d box = robot_bounds(robot);
  if (box.isEmpty()) return {};
  box.min().array() -= grow + res;
  box.max().array() += grow + res;

  std::set<octomap::OcTreeKey, bool (*)(const octomap::OcTreeKey&, const octomap::OcTreeKey&)> found(
      [](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
        return std::lexicographical_compare(&a.k[0], &a.k[3], &b.k[0], &b.k[3]);
      });
  const double half_diagonal = res * std::sqrt(3.0) / 2;
  std::vector<const InflatedShape*> near;
  const octomap::point3d lo(box.min().x(), box.min().y(), box.min().z()), hi(box.max().x(), box.max().y(), box.max().z());
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    // A pruned leaf stands for (size / res)³ finest voxels: test each.
    const double size = it.getSize();
    const int m = std::max(1, static_cast<int>(std::lround(size / res)));
    const octomap::point3d c = it.getCoordinate();
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
          const Eigen::Vector3d vc(c.x() - size / 2 + (i + 0.5) * res, c.y() - size / 2 + (j + 0.5) * res,
                                   c.z() - size / 2 + (k + 0.5) * res);
          if (!box.contains(vc)) continue;
          // Most voxels near the robot's bounds are far from every shape: a ball test spares their samples.
          near.clear();
          for (const auto& s : shapes)
            if (s.may_meet(vc, half_diagonal)) near.push_back(&s);
          bool hit = false;
          for (int a = 0; a < n && !hit && !near.empty(); ++a)
            for (int b = 0; b < n && !hit; ++b)
              for (int d = 0; d < n && !hit; ++d) {
                const Eigen::Vector3d p = vc + Eigen::Vector3d(a * spacing - res / 2, b * spacing - res / 2,
                                                               d * spacing - res / 2);
                for (const auto* s : near)
                  if (s->contains(p)) { hit = true; break; }
              }
          if (hit) found.insert(tree.coordToKey(octomap::point3d(vc.x(), vc.y(), vc.z())));
        }
  }
  return {found.begin(), found.end()};
}

}  // namespace cellmap::kit
