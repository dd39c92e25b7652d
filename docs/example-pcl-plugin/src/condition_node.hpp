#pragma once
#include "cellmap/sdk.hpp"

namespace example_pcl {

// example_pcl.keep_between: a PCL filter the project does not have, wrapped as a node through cellmap/pcl.hpp.
class ConditionNode final : public cellmap::Node {
 public:
  static cellmap::NodeSpec spec();
  explicit ConditionNode(const cellmap::Params& p);
  void run(cellmap::Context& ctx) override;

 private:
  std::string field_;
  double min_, max_;
};

}  // namespace example_pcl
