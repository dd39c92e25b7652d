#pragma once
#include "cellmap/sdk.hpp"

namespace example {

// Moves every point by a fixed offset: the smallest useful node, to show the shape of one.
class TranslateNode final : public cellmap::Node {
 public:
  static constexpr cellmap::Input<cellmap::PointCloud> kCloud{"cloud"};
  static constexpr cellmap::Output<cellmap::PointCloud> kCloudOut{"cloud"};

  static cellmap::NodeSpec spec();
  void params(cellmap::ParamBinder& b);
  void run(cellmap::Context& ctx) override;

 private:
  Eigen::Vector3f offset_ = Eigen::Vector3f::Zero();
};

}  // namespace example
