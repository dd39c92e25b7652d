#pragma once
#include "cellmap/sdk.hpp"
#include "description.hpp"

namespace cellmap::robot {

// robot.model: URDF + meshes + joint positions -> posed RobotModel and its sampled cloud.
class ModelNode final : public Node {
 public:
  static constexpr Output<RobotModel> kRobot{"robot"};
  static constexpr Output<PointCloud> kCloud{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path urdf_;
  PackageLookup lookup_;
  Geometry geometry_ = Geometry::Collision;
  Geometry surface_ = Geometry::Surface;
  std::map<std::string, double> joints_;
  std::string base_frame_;
  double density_ = 0;
  std::uint64_t seed_ = 0;
};

}  // namespace cellmap::robot
