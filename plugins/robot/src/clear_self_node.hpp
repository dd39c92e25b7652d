#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// robot.clear_self: frees the occupied voxels that meet the robot's own shapes, so a planner does not start
// in collision, and what moves with the arm, so that it does not meet it as soon as the arm moves.
class ClearSelfNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kOccupancy{"occupancy"};
  static constexpr Input<RobotModel> kRobot{"robot"};
  static constexpr OptionalInput<VoxelEditSet> kEdits{"voxel_edits"};
  static constexpr OptionalInput<OccupancyMap> kSensed{"sensed"};
  static constexpr Output<OccupancyMap> kOccupancyOut{"occupancy"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  enum class Attached { Keep, Warn, Free };
  double padding_ = 0.02;
  int samples_ = 5;
  Attached attached_ = Attached::Free;
  double attached_extent_ = 0.5;
  double reach_ = 0;
};

}  // namespace cellmap::robot
