#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// robot.self_filter: removes the registered robot's own points from the map.
class SelfFilterNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Input<RigidTransform> kTransform{"transform"};
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr OptionalInput<PointCloud> kRobotCloud{"robot_cloud"};
  static constexpr OptionalInput<ScanSet> kScans{"scans"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};
  static constexpr Output<PointCloud> kRemoved{"removed"};
  static constexpr Output<ScanSet> kScansOut{"scans"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool shapes_ = false;
  double distance_ = 0, padding_ = 0, scale_ = 1;
};

}  // namespace cellmap::robot
