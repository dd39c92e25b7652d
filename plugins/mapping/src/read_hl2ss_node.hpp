#pragma once
#include "cellmap/sdk.hpp"
#include "hl2ss_reader.hpp"

namespace cellmap::mapping {

class ReadHl2ssNode final : public Node {
 public:
  static constexpr Output<DepthSequence> kDepth{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  Hl2ssOptions options_;
  double pace_ = 0;
};

}  // namespace cellmap::mapping
