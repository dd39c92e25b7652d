#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// robot.self_filter: removes the registered robot's own points from the map.
class SelfFilterNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool shapes_ = false;
  double distance_ = 0, padding_ = 0, scale_ = 1;
};

}  // namespace cellmap::robot
