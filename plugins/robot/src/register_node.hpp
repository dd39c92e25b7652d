#pragma once
#include <deque>
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "joint_fit.hpp"
#include "registration.hpp"

namespace cellmap::robot {

// robot.register: finds the robot in the map from a seed; coarse ICP, Ceres refinement, covariance.
class RegisterNode final : public Node {
 public:
  static constexpr Input<PointCloud> kMap{"map"};
  static constexpr Input<PointCloud> kRobot{"robot"};
  static constexpr Input<RigidTransform> kSeed{"seed"};
  static constexpr OptionalInput<RobotModel> kModel{"model"};
  static constexpr OptionalInput<ScanSet> kScans{"scans"};
  static constexpr Output<RigidTransform> kTransform{"transform"};
  static constexpr Output<MetricReport> kQuality{"quality"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;
  // The height of the base's underside in the base frame (foot_point: robot.model's foot, found on the surface
  // geometry); none when neither the base link nor a link fixed to it has geometry.
  static std::optional<double> foot_height(const RobotModel& model, const std::string& cloud_frame);

 private:
  // With scans: the share of the posed robot the frames saw through (see_through.hpp), as figures, and a doubt
  // above max_seen_through; and one when the frames disagree beyond max_disagreement or max_disagreement_ratio.
  void check_against_scans(Context& ctx, const ScanSet& scans, const PointCloud& map, const PointCloud& robot,
                         RegistrationResult& r, std::vector<std::pair<std::string, MetricValue>>& figures);

  // With the posed model: each joint's value as the map shows it (joint_fit.hpp), as figures, and, when `judge`,
  // a doubt for one beyond max_joint_offset (max_joint_shift) and joint_offset_sigmas.
  void check_joints(Context& ctx, const RobotModel& model, const PointCloud& map, bool judge, RegistrationResult& r,
                    std::vector<std::pair<std::string, MetricValue>>& figures);
  // The frames disagree beyond max_disagreement or max_disagreement_ratio of their noise, or a bias of the range
  // explains more than max_range_share of it: check_against_scans's doubts about the map itself.
  bool blurred(const ScanSet& scans) const;
  bool disagrees_over_noise(const ScanSet& scans) const;

  RegistrationOptions opt_;
  double max_joint_offset_ = 0.3 * M_PI / 180.0;
  double max_joint_shift_ = 0.005;
  double joint_offset_sigmas_ = 6;
  bool fail_on_doubt_ = true;
  double max_seen_through_ = 0.03;
  double max_disagreement_ = 0.0026;
  double max_disagreement_ratio_ = 1.3;
  double max_range_share_ = 0.15;
  std::string doubt_advice_;  // what to do about a doubt, for the line that stops the run
  bool mesh_ = false;
  std::deque<bool> preset_overridden_;  // per preset parameter: set by the graph (a deque: references stay valid)
};

}  // namespace cellmap::robot
