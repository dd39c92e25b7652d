#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class EditNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kOccupancy{"occupancy"};
  static constexpr Input<VoxelEditSet> kVoxelEdits{"voxel_edits"};
  static constexpr Output<OccupancyMap> kOccupancyOut{"occupancy"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool strict_ = true;
};

}  // namespace cellmap::occupancy
