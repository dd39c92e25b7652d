#pragma once
#include <Eigen/Geometry>
#include <optional>

#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// robot.seed: the hologram's pose (where the user put the robot's base) as a transform base -> map.
class SeedNode final : public Node {
 public:
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<RigidTransform> kTransform{"transform"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path file_;
  std::vector<double> xyz_;
  bool quaternion_set_ = false;
  Eigen::Isometry3d pose_ = Eigen::Isometry3d::Identity();
  std::string base_frame(const RobotModel* robot) const;

  std::optional<std::string> base_frame_;
  std::string map_frame_;
};

}  // namespace cellmap::robot
