#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "voxel_grid.hpp"

namespace cellmap::filters {

class VoxelGridNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  VoxelGridOptions options_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
