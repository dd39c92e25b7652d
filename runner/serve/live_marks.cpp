#include "live_marks.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

namespace cellmap::serve {

void LiveMarks::reset(const LiveBasis& basis, std::size_t shown) {
  workspace_ = basis.workspace;
  tree_ = workspace_ && workspace_->tree && basis.registered ? workspace_->tree.get() : nullptr;
  robot_.clear();
  if (!tree_) {
    cells_.clear();
    marked_ = 0;
    return;
  }
  to_base_ = basis.map_to_base;
  map_frame_ = basis.map_frame;
  const double res = tree_->getResolution();
  const int up = basis.leaf > res ? static_cast<int>(std::lround(std::log2(basis.leaf / res))) : 0;
  depth_ = static_cast<unsigned>(std::max(1, static_cast<int>(tree_->getTreeDepth()) - up));
  reach2_ = 0;
  for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it)
    if (tree_->isNodeOccupied(*it)) reach2_ = std::max<double>(reach2_, it.getCoordinate().norm_sq());
  // The pass removed the robot's own points and cleared its volume; a frame's points on the robot are not
  // the workspace's, so the cells the robot's surface meets, and their neighbours, are never marked.
  if (basis.robot)
    for (const auto& p : basis.robot->points) {
      octomap::OcTreeKey k;
      if (!tree_->coordToKeyChecked(octomap::point3d(p.x(), p.y(), p.z()), depth_, k)) continue;
      const int step = 1 << (tree_->getTreeDepth() - depth_);  // a key's units are the finest cells
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz)
            robot_.insert(octomap::OcTreeKey(static_cast<std::uint16_t>(k[0] + dx * step),
                                             static_cast<std::uint16_t>(k[1] + dy * step),
                                             static_cast<std::uint16_t>(k[2] + dz * step)));
    }
  marked_ = 0;
  for (auto it = cells_.begin(); it != cells_.end();) {
    if (it->second.frame < shown || held(it->first) || robot_.count(it->first)) {
      it = cells_.erase(it);
    } else {
      marked_ += it->second.hits >= kMinHits;
      ++it;
    }
  }
}

bool LiveMarks::held(const octomap::OcTreeKey& k) const {
  const auto* n = tree_->search(k, depth_);
  return n && tree_->isNodeOccupied(n);
}

bool LiveMarks::add(const PointCloud& points, std::size_t frame) {
  if (!tree_ || points.frame != map_frame_) return false;
  bool fresh = false;
  const Eigen::Matrix3f r = to_base_.linear().cast<float>();
  const Eigen::Vector3f t = to_base_.translation().cast<float>();
  for (const auto& p : points.points) {
    const Eigen::Vector3f b = r * p + t;
    if (!b.allFinite() || b.squaredNorm() > reach2_) continue;
    octomap::OcTreeKey k;
    if (!tree_->coordToKeyChecked(octomap::point3d(b.x(), b.y(), b.z()), depth_, k)) continue;
    auto it = cells_.find(k);
    if (it == cells_.end()) {
      if (robot_.count(k) || held(k)) continue;
      it = cells_.emplace(k, Cell{frame, 0}).first;
    }
    if (++it->second.hits == kMinHits) {
      it->second.frame = frame;
      ++marked_;
      fresh = true;
    }
  }
  return fresh;
}

std::shared_ptr<Buffer> LiveMarks::buffer() const {
  auto b = std::make_shared<Buffer>();
  b->stride = 3;
  b->count = b->total = marked_;
  b->bytes.reserve(marked_ * 12);
  for (const auto& [k, cell] : cells_) {
    if (cell.hits < kMinHits) continue;
    const octomap::point3d c = tree_->keyToCoord(k, depth_);
    for (float f : {c.x(), c.y(), c.z()}) b->bytes.append(reinterpret_cast<const char*>(&f), sizeof f);
  }
  return b;
}

}  // namespace cellmap::serve
