#pragma once
#include "capture_params.hpp"
#include "cellmap/sdk.hpp"
#include "cellmap/types/depth.hpp"

namespace cellmap::hl2ss {

// The live source of a walk: hl2ss.capture's recording, and the recording so far as a depth sequence after each
// frame, so the fuser follows the walk (docs/live.md).
class StreamNode final : public Node {
 public:
  static constexpr Output<DepthSequence> kDepth{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  CaptureOptions options_;
};

}  // namespace cellmap::hl2ss
