#pragma once
#include "cellmap/sdk.hpp"

namespace example_pcl {

// example_pcl.keep_between: a PCL filter the project does not have, wrapped as a node through cellmap/pcl.hpp.
class ConditionNode final : public cellmap::Node {
 public:
  static constexpr cellmap::Input<cellmap::PointCloud> kCloud{"cloud"};
  static constexpr cellmap::Output<cellmap::PointCloud> kCloudOut{"cloud"};

  static cellmap::NodeSpec spec();
  void params(cellmap::ParamBinder& b);
  void run(cellmap::Context& ctx) override;

 private:
  std::string field_;
  double min_ = 0, max_ = 1;
};

}  // namespace example_pcl
