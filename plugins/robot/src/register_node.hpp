#pragma once
#include <deque>

#include "cellmap/sdk.hpp"
#include "registration.hpp"

namespace cellmap::robot {

// robot.register: finds the robot in the map from a seed; coarse ICP, Ceres refinement, covariance.
class RegisterNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;

 private:
  RegistrationOptions opt_;
  bool fail_on_doubt_ = true;
  bool mesh_ = false;
  std::deque<bool> preset_overridden_;  // per preset parameter: set by the graph (a deque: references stay valid)
};

}  // namespace cellmap::robot
