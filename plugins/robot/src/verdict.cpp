#include "verdict.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cmath>
#include <string>
#include <vector>

namespace cellmap::robot {

namespace {
std::string describe_pose(const Eigen::Isometry3d& base_from_map) {
  const Eigen::Isometry3d p = base_from_map.inverse();
  const Eigen::Vector3d x = p.linear().col(0);
  return fmt::format("({:.3f}, {:.3f}, {:.3f}) m yaw {:.1f} deg", p.translation().x(), p.translation().y(),
                     p.translation().z(), std::atan2(x.y(), x.x()) * 180 / M_PI);
}

// The first quality gate the fit misses, or empty.
std::string failure_of(const RegistrationResult& res, const RegistrationOptions& opt) {
  if (res.fitness < opt.min_fitness)
    return fmt::format("poor fit: inlier ratio {:.3f} is below min_fitness {:.3f} (rmse {:.4f} m); "
                       "move the seed closer to the robot's base or add yaw_restarts",
                       res.fitness, opt.min_fitness, res.rmse);
  if (!(res.rmse <= opt.max_rmse))
    return fmt::format("poor fit: rmse {:.4f} m is above max_rmse {:.4f} m (inlier ratio {:.3f})", res.rmse,
                       opt.max_rmse, res.fitness);
  if (!res.covariance_ok) return "the fit is degenerate: Ceres could not estimate the pose covariance";
  return {};
}

// Why the fit is in doubt, each a clause; none when it is not.
std::vector<std::string> doubts_of(const RegistrationResult& res, const RegistrationOptions& opt,
                                   const Eigen::Vector3d& foot) {
  std::vector<std::string> doubts;
  if (res.margin < opt.min_margin)
    doubts.push_back(fmt::format(
        "the best pose {} scores {:.3f}, a rival {:.1f} cm / {:.1f} deg away at {} scores {:.3f} (margin {:.3f} < "
        "min_margin {:.3f}); move the seed closer to the robot's base, add yaw_restarts or give scans",
        describe_pose(res.base_from_map), res.score, res.rival_distance * 100, res.rival_angle * 180 / M_PI,
        describe_pose(res.rival_base_from_map), res.rival_score, res.margin, opt.min_margin));
  if (res.fit_turn_sigma > opt.max_fit_turn_sigma) {
    const Eigen::Vector3d& a = res.fit_turn_axis;
    const std::string axis = std::abs(a.z()) > 0.95 ? "its base's z"
                             : std::abs(a.x()) > 0.95 ? "its base's x"
                             : std::abs(a.y()) > 0.95 ? "its base's y"
                                                      : fmt::format("({:.2f}, {:.2f}, {:.2f}) in its base frame",
                                                                    a.x(), a.y(), a.z());
    doubts.push_back(fmt::format(
        "the robot's shape pins its turn about {} only to {:.2f} deg, 1 sigma of the fit alone, above "
        "max_fit_turn_sigma {:.2f} deg: as posed, it is near-symmetric about that axis, so a few millimetres of "
        "map error turn it there unseen; record the robot with its arm reaching away from that axis (and give "
        "robot.model those joint values), or set on_doubt: warn (the cell's params) to go on with the fit flagged",
        axis, res.fit_turn_sigma * 180 / M_PI, opt.max_fit_turn_sigma * 180 / M_PI));
  }
  if (opt.doubt_without_support && res.support_left_out)
    doubts.push_back(fmt::format(
        "{} (max_support_gap {:.1f} mm, max_support_gap_sigmas {:.1f}), so it stands on something its URDF does not "
        "hold (a plate, a riser, wheels) and nothing checks the map's error off the base's height and tilt; add "
        "what it stands on to the URDF, or reference the robot in depth frames (cell_mesh_frames.yaml)",
        support_gap_clause(res), opt.max_support_gap * 1e3, opt.max_support_gap_sigmas));
  if (opt.doubt_without_support && opt.support && !res.support && !res.support_left_out)
    doubts.push_back(fmt::format(
        "no surface the robot stands on was found under its base (at ({:.3f}, {:.3f}, {:.3f}) m in the map, within "
        "{:.2f} m around it and {:.2f} m either way along its mount), so nothing holds the map's error off the "
        "base's height and tilt; check the seed's height, or reference the robot in depth frames "
        "(cell_mesh_frames.yaml)",
        foot.x(), foot.y(), foot.z(), opt.support_search.radius, opt.support_search.search_height));
  return doubts;
}
}  // namespace

std::string support_gap_clause(const RegistrationResult& res) {
  return fmt::format("the robot's own points, fitted without the surface found under its base, put it {:.1f} mm {} "
                     "than the fit held on it ({:.1f} sigmas)",
                     std::abs(res.support_gap) * 1e3, res.support_gap > 0 ? "higher" : "lower",
                     std::abs(res.support_gap) / std::max(1e-9, res.support_gap_sigma));
}

void judge_fit(RegistrationResult& res, const RegistrationOptions& opt, const Eigen::Vector3d& foot) {
  res.failure = failure_of(res, opt);
  res.ok = res.failure.empty();
  const std::vector<std::string> doubts = doubts_of(res, opt, foot);
  if (!doubts.empty()) {
    res.doubtful = true;
    res.doubt = "doubtful fit: " + fmt::format("{}", fmt::join(doubts, "; and "));
  }
}

}  // namespace cellmap::robot
