#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::mapping {

// The first frames of a sequence: a walk cut short, to see what the map of part of a walk holds.
class TakeFramesNode final : public Node {
 public:
  static constexpr Input<DepthSequence> kDepth{"depth"};
  static constexpr Output<DepthSequence> kDepthOut{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  int count_ = 0;
};

}  // namespace cellmap::mapping
