#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "crop.hpp"

namespace cellmap::filters {

class CropNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  CropRegion region_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
