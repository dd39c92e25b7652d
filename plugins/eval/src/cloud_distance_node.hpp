#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::eval {

// eval.cloud_distance: nearest-neighbour distances of a cloud to a reference, restricted to the overlap.
class CloudDistanceNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};
  static constexpr Input<PointCloud> kReference{"reference"};
  static constexpr Output<MetricReport> kMetrics{"metrics"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  double max_distance_ = 0, histogram_max_ = 0;
  int bins_ = 50;
  bool both_ = true;
  std::string csv_;
};

}  // namespace cellmap::eval
