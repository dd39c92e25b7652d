#pragma once
#include "cellmap/sdk.hpp"
#include "tum_reader.hpp"

namespace cellmap::mapping {

class ReadTumNode final : public Node {
 public:
  static constexpr Output<DepthSequence> kDepth{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  TumOptions options_;
  double pace_ = 0;
};

}  // namespace cellmap::mapping
