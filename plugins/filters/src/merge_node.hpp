#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "merge.hpp"

namespace cellmap::filters {

class MergeNode final : public Node {
 public:
  static constexpr MultiInput<PointCloud> kClouds{"clouds"};
  static constexpr Output<PointCloud> kCloud{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  NanPolicy nan_;
};

}  // namespace cellmap::filters
