#pragma once
#include "cellmap/sdk.hpp"

namespace example {

// Moves every point by a fixed offset: the smallest useful node, to show the shape of one.
class Translate final : public cellmap::Node {
 public:
  static cellmap::NodeSpec spec();
  explicit Translate(const cellmap::Params& p);
  void run(cellmap::Context& ctx) override;

 private:
  Eigen::Vector3f offset_;
};

}  // namespace example
