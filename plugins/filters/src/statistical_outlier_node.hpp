#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "statistical_outlier.hpp"

namespace cellmap::filters {

class StatisticalOutlierNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  StatisticalOutlierOptions options_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
