#pragma once
#include "cellmap/sdk.hpp"
#include "depth_fusion.hpp"

namespace cellmap::mapping {

class DepthFuserNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  FusionOptions options_;
  int frame_step_ = 1;
  bool calibrate_ = false, level_poses_ = true, offset_set_ = false, edge_set_ = false;
  Eigen::Vector3d up_{0, 1, 0};
};

}  // namespace cellmap::mapping
