#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class ReadEditsNode final : public Node {
 public:
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<VoxelEditSet> kVoxelEdits{"voxel_edits"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

}  // namespace cellmap::occupancy
