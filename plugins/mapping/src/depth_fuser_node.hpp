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
};

}  // namespace cellmap::mapping
