#pragma once
#include "cellmap/sdk.hpp"
#include "registration.hpp"

namespace cellmap::robot {

// robot.register: finds the robot in the map from a seed; coarse ICP, Ceres refinement, covariance.
class RegisterNode final : public Node {
 public:
  static NodeSpec spec();
  explicit RegisterNode(const Params& p);
  void run(Context& ctx) override;

 private:
  RegistrationOptions opt_;
  bool fail_on_doubt_ = true;
};

}  // namespace cellmap::robot
