#pragma once
// Header-only, so the kit itself does not link OctoMap: include it where OctoMap is linked (robot.clear_self).
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::kit {

// Occupied voxels (at the tree's finest resolution, pruned leaves split) near the robot, found in one pass.
// Each voxel is tested at samples³ points spread over it, corners and faces included.
struct RobotVoxels {
  // Voxels a sample of which lies in the shapes grown by `padding`: what the samples see.
  std::vector<octomap::OcTreeKey> meeting;
  // Voxels a sample of which lies in the shapes grown by a further half diagonal of the sample spacing, so every
  // voxel that meets the grown shapes anywhere is here (and a few that come within that distance). Holds `meeting`.
  std::vector<octomap::OcTreeKey> conservative;
};

namespace detail {

struct Probe {
  const InflatedShape* shape;
  InflatedShape::BallMemo* memo;
};

// Whether a sample of the lattice box lo..hi (sample indices per axis, inclusive; sample i at corner + i spacing)
// lies in one of the shapes probes[first, end). The box's ball answers for all its samples where it can (a mesh
// tells from one distance, and when closed one winding number, that the whole ball is in or out); else the box is
// split in two along its longest side, down to single samples. Shapes still unsure are appended to `shapes`, a
// scratch stack, and taken off again.
inline bool samples_meet(std::vector<Probe>& shapes, std::size_t first, const Eigen::Vector3d& corner,
                         double spacing, const Eigen::Array3i& lo, const Eigen::Array3i& hi) {
  const std::size_t end = shapes.size();
  if ((lo == hi).all()) {
    const Eigen::Vector3d p = corner + spacing * lo.cast<double>().matrix();
    for (std::size_t i = first; i < end; ++i)
      if (shapes[i].shape->contains(p)) return true;
    return false;
  }
  const Eigen::Vector3d centre = corner + spacing * (lo + hi).cast<double>().matrix() / 2;
  const double radius = spacing * (hi - lo).cast<double>().matrix().norm() / 2;
  for (std::size_t i = first; i < end; ++i) {
    const auto ball = shapes[i].shape->ball(centre, radius, *shapes[i].memo);
    if (ball == InflatedShape::Ball::Inside) {
      shapes.resize(end);
      return true;
    }
    if (ball == InflatedShape::Ball::Unsure) shapes.push_back(shapes[i]);
  }
  bool hit = false;
  if (shapes.size() > end) {
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    Eigen::Array3i mid_hi = hi, mid_lo = lo;
    mid_hi[axis] = (lo[axis] + hi[axis]) / 2;
    mid_lo[axis] = mid_hi[axis] + 1;
    hit = samples_meet(shapes, end, corner, spacing, lo, mid_hi) || samples_meet(shapes, end, corner, spacing, mid_lo, hi);
  }
  shapes.resize(end);
  return hit;
}

// Whether one of the voxel's samples³ samples (corners and faces included) lies in one of `shapes`.
// `memos` holds one per shape.
inline bool voxel_meets(const std::vector<InflatedShape>& shapes, const Eigen::Vector3d& vc, double res, int n,
                        std::vector<InflatedShape::BallMemo>& memos, std::vector<Probe>& scratch) {
  const double half_diagonal = res * std::sqrt(3.0) / 2;
  scratch.clear();
  for (std::size_t i = 0; i < shapes.size(); ++i)
    if (shapes[i].may_meet(vc, half_diagonal)) scratch.push_back({&shapes[i], &memos[i]});
  if (scratch.empty()) return false;
  return samples_meet(scratch, 0, vc - Eigen::Vector3d::Constant(res / 2), res / (n - 1), Eigen::Array3i::Zero(),
                      Eigen::Array3i::Constant(n - 1));
}

}  // namespace detail

// Calls f(centre) for each finest-resolution voxel of the occupied leaves whose centre lies in `box`: a pruned
// leaf stands for (size / res)³ finest voxels.
template <class F>
void for_each_occupied_voxel(const octomap::OcTree& tree, const Eigen::AlignedBox3d& box, F&& f) {
  const double res = tree.getResolution();
  const octomap::point3d lo(box.min().x(), box.min().y(), box.min().z());
  const octomap::point3d hi(box.max().x(), box.max().y(), box.max().z());
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double size = it.getSize();
    const int m = std::max(1, static_cast<int>(std::lround(size / res)));
    const octomap::point3d c = it.getCoordinate();
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        for (int k = 0; k < m; ++k) {
          const Eigen::Vector3d vc(c.x() - size / 2 + (i + 0.5) * res, c.y() - size / 2 + (j + 0.5) * res,
                                   c.z() - size / 2 + (k + 0.5) * res);
          if (box.contains(vc)) f(vc);
        }
  }
}

inline RobotVoxels robot_voxels(const octomap::OcTree& tree, const RobotModel& robot, double padding, int samples) {
  const double res = tree.getResolution();
  const int n = std::max(2, samples);
  const double spacing = res / (n - 1);
  const double grow = padding + spacing * std::sqrt(3.0) / 2;
  const auto grown = inflate_robot(robot, grow, 1.0);
  std::vector<InflatedShape> exact;
  for (const auto& s : grown) exact.push_back(s.regrown(padding));
  Eigen::AlignedBox3d box = robot_bounds(robot);
  if (box.isEmpty()) return {};
  box.min().array() -= grow + res;
  box.max().array() += grow + res;

  std::vector<octomap::OcTreeKey> keys;
  for_each_occupied_voxel(tree, box, [&](const Eigen::Vector3d& c) { keys.push_back(tree.coordToKey(c.x(), c.y(), c.z())); });
  std::sort(keys.begin(), keys.end(), [](const octomap::OcTreeKey& a, const octomap::OcTreeKey& b) {
    return std::lexicographical_compare(&a.k[0], &a.k[3], &b.k[0], &b.k[3]);
  });
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());

  // 0: outside, 1: within the conservative growth only, 2: meeting the shapes grown by padding too.
  std::vector<unsigned char> verdict(keys.size(), 0);
#pragma omp parallel
  {
    std::vector<detail::Probe> scratch;
    // Shared by a shape grown and regrown: the same frame and mesh, so the same distances and winding numbers.
    std::vector<InflatedShape::BallMemo> memos(grown.size());
#pragma omp for schedule(dynamic, 8)
    for (long v = 0; v < static_cast<long>(keys.size()); ++v) {
      const octomap::point3d c = tree.keyToCoord(keys[v]);
      const Eigen::Vector3d vc(c.x(), c.y(), c.z());
      if (!detail::voxel_meets(grown, vc, res, n, memos, scratch)) continue;
      verdict[v] = detail::voxel_meets(exact, vc, res, n, memos, scratch) ? 2 : 1;
    }
  }
  RobotVoxels out;
  for (std::size_t v = 0; v < keys.size(); ++v) {
    if (verdict[v] >= 1) out.conservative.push_back(keys[v]);
    if (verdict[v] == 2) out.meeting.push_back(keys[v]);
  }
  return out;
}

}  // namespace cellmap::kit
