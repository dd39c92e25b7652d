#pragma once
#include "cellmap/sdk.hpp"
#include "stream_recorder.hpp"

namespace cellmap::mapping {

class ReadStreamRecorderNode final : public Node {
 public:
  static constexpr Output<DepthSequence> kDepth{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  StreamRecorderOptions options_;
  double pace_ = 0;
};

}  // namespace cellmap::mapping
