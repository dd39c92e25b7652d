#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::io {

class CloudStatsNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};

  static NodeSpec spec();
  void run(Context& ctx) override;
};

}  // namespace cellmap::io
