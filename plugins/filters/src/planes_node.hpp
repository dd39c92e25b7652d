#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "planes.hpp"

namespace cellmap::filters {

class PlanesNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};
  static constexpr Output<MetricReport> kPlanes{"planes"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  PlanesOptions options_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
