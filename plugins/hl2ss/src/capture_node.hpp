#pragma once
#include "capture_params.hpp"
#include "cellmap/sdk.hpp"

namespace cellmap::hl2ss {

class CaptureNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  CaptureOptions options_;
};

}  // namespace cellmap::hl2ss
