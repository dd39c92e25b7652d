#pragma once
#include "cellmap/sdk.hpp"
#include "coverage_cast.hpp"
#include "coverage_standpoints.hpp"

namespace cellmap::occupancy {

// What of the robot's reach a walk has seen, without ground truth: the scans ray-cast into a grid about the
// base, the unseen surface (unknown cells bordering known free space) against the seen (occupied cells), and
// where to stand to see the largest unseen patches.
class CoverageNode final : public Node {
 public:
  static constexpr Input<ScanSet> kScans{"scans"};
  static constexpr OptionalInput<RigidTransform> kTransform{"transform"};
  static constexpr OptionalInput<OccupancyMap> kOccupancy{"occupancy"};
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<PointCloud> kUnseen{"unseen"};
  static constexpr Output<PointCloud> kStandpoints{"standpoints"};
  // The "cell done": under this share of the reachable surface unseen.
  static constexpr double kDoneShare = 0.05;
  static constexpr std::size_t kMaxCells = 50'000'000;  // the grid's cells, at most (the demo's: 222 000)

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  double leaf_ = 0.1;
  CastOptions cast_;
  StandpointOptions stand_;
};

}  // namespace cellmap::occupancy
