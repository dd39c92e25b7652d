#pragma once
// A live walk's frames marked into the shown workspace between passes (cellmap live, docs/live.md): each frame's
// points (the per-frame chain's delta, in the map frame) become the cells the last pass's workspace does not yet
// hold, so the page shows the walk frame by frame; the next pass's workspace, cleaned and padded, replaces them.
#include <octomap/OcTree.h>

#include <cstddef>
#include <memory>
#include <unordered_map>
#include <unordered_set>

#include "cellmap/types/cloud.hpp"
#include "scene.hpp"

namespace cellmap::serve {

class LiveMarks {
 public:
  // Starts from a pass's scene, which holds the walk's first `shown` frames: marks of later frames are kept
  // when the new workspace does not hold their cells either.
  void reset(const LiveBasis& basis, std::size_t shown);
  // Marks the cells of `points` (map frame) that the workspace leaves free and unknown, inside its reach and off
  // the robot, for the walk's frame `frame`. Returns whether any cell is new; points of another frame than the
  // registration's map are left alone.
  bool add(const PointCloud& points, std::size_t frame);
  // Rows of x y z (cell centres, base frame).
  std::shared_ptr<Buffer> buffer() const;
  bool ready() const { return tree_ != nullptr; }
  // A cell is marked once this many of the walk's points fell in it: a surface gives a frame dozens, a stray
  // range one or two, which the pass's outlier removal would drop.
  static constexpr std::uint32_t kMinHits = 5;

 private:
  bool held(const octomap::OcTreeKey& k) const;

  std::shared_ptr<const OccupancyMap> workspace_;
  const octomap::OcTree* tree_ = nullptr;
  unsigned depth_ = 16;  // the tree depth of a cell of the unpadded leaf
  Eigen::Isometry3d to_base_ = Eigen::Isometry3d::Identity();
  std::string map_frame_;
  double reach2_ = 0;  // squared: the farthest occupied cell from the base (the graph's crop is a sphere about it)
  std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> robot_;  // cells the robot's surface meets, grown by one
  struct Cell {
    std::size_t frame = 0;   // the walk's frame that marked it
    std::uint32_t hits = 0;  // points of the frames so far in it
  };
  std::unordered_map<octomap::OcTreeKey, Cell, octomap::OcTreeKey::KeyHash> cells_;  // reached, marked or not yet
  std::size_t marked_ = 0;
};

}  // namespace cellmap::serve
