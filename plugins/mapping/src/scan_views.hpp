#pragma once
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <unordered_set>

#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// Which frames' scans add rays: a frame taken where an earlier one stood, looking the same way, casts the rays the
// scans already hold (a person standing still, a walk looped over the same ground), so the fuser keeps its points
// in the cloud and leaves its scan empty. The scans, and what coverage costs to cast them, then grow with the
// ground walked and the ways looked, not with the time (docs/live.md, "Memory"). The decision depends on the
// poses alone, in frame order, so a walk fused at once and one fused as it streams keep the same scans.
class ScanViews {
 public:
  // `cell`: the edge of the cells a sensor position is binned into (m, > 0); `angle_deg`: the width of a view
  // direction's bins (degrees, > 0).
  ScanViews(double cell, double angle_deg);

  // True the first time a sensor pose's bin is seen (and then remembered); false for every later pose in it.
  // `axis` is the sensor's view direction in its own frame (view_axis).
  bool fresh(const Eigen::Isometry3d& camera_to_world, const Eigen::Vector3d& axis);
  // The same, with the view axis of `seq`'s rays, taken once: the views are one walk's, of one sensor, and a live
  // run asks for every frame.
  bool fresh(const Eigen::Isometry3d& camera_to_world, const DepthSequence& seq);
  std::size_t size() const { return seen_.size(); }

 private:
  using Key = std::array<std::int32_t, 6>;  // the position's cell, the cube face, the direction's cell on it
  struct Hash {
    std::size_t operator()(const Key& k) const;
  };
  double cell_, bin_;
  std::optional<Eigen::Vector3d> axis_;
  std::unordered_set<Key, Hash> seen_;
};

// The sensor's view direction in its own frame: the mean of its rays (the ray table's), unit length; throws
// Error when the sequence has no ray.
Eigen::Vector3d view_axis(const DepthSequence& seq);

}  // namespace cellmap::mapping
