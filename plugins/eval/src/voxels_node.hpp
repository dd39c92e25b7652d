#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "voxel_eval.hpp"

namespace cellmap::eval {

// eval.voxels: false-positive and false-negative voxels of an occupancy map against ground-truth objects.
class VoxelsNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kMap{"map"};
  static constexpr OptionalInput<ZoneSet> kObjects{"objects"};
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<MetricReport> kMetrics{"metrics"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::optional<std::filesystem::path> objects_file_;
  VoxelParams params_;
  std::string csv_;
  double robot_margin_ = 0.1;
  double object_margin_ = 0.075;
};

}  // namespace cellmap::eval
