#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "planes.hpp"

namespace cellmap::filters {

class PlanesNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  PlanesOptions options_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
