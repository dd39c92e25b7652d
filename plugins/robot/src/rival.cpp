#include "rival.hpp"

#include <algorithm>
#include <cmath>

namespace cellmap::robot {

namespace {
// A pose that settled away from the best one, as the doubt check weighs it.
struct Rival {
  Eigen::Isometry3d base_from_map;
  double score, distance, angle;  // kernel score; m and rad from the best
};
// At most this many close rivals are refined to see whether they come back (each costs one fine fit).
constexpr int kRivalChecks = 3;

// How far apart two base poses are: the base origin's shift and the relative rotation's angle.
void pose_distance(const Eigen::Isometry3d& a_base_from_x, const Eigen::Isometry3d& b_base_from_x, double& metres,
                   double& radians) {
  const Eigen::Isometry3d rel = a_base_from_x * b_base_from_x.inverse();
  metres = rel.translation().norm();
  radians = Eigen::AngleAxisd(rel.linear()).angle();
}

// How far a pose must be from the best to be a rival: farther than doubt_distance / doubt_angle and outside the
// fit's own 3 sigma (a pose the covariance already allows is the same answer, not a rival).
struct Distinct {
  double metres, radians;
  bool operator()(double dm, double da) const { return dm > metres || da > radians; }
};
Distinct distinct_from(const RegistrationResult& res, const RegistrationOptions& opt) {
  return {std::max(opt.doubt_distance, 3 * std::sqrt(res.covariance.bottomRightCorner<3, 3>().trace())),
          std::max(opt.doubt_angle, 3 * std::sqrt(res.covariance.topLeftCorner<3, 3>().trace()))};
}

// The runs that settled distinct from the best, best score first.
std::vector<Rival> distinct_runs(const std::vector<CoarseRun>& runs, const CoarseRun& best, const FitView& fit,
                                 const Distinct& far) {
  std::vector<Rival> rivals;
  for (const auto& r : runs) {
    double dm, da;
    pose_distance(r.icp.base_from_map, best.icp.base_from_map, dm, da);
    if (far(dm, da)) rivals.push_back({r.icp.base_from_map * fit.map_in_plane, r.score, dm, da});
  }
  std::sort(rivals.begin(), rivals.end(), [](const Rival& a, const Rival& b) { return a.score > b.score; });
  return rivals;
}

// The first rival the fine fit does not bring back to the best pose; null when every one came back.
const Rival* first_rival(const std::vector<Rival>& rivals, const FitView& fit, const RefineOptions& ropt,
                         const RegistrationOptions& opt, const Distinct& far, RegistrationResult& res) {
  for (const auto& r : rivals) {
    if (res.score - r.score >= opt.min_margin || res.rivals_merged >= kRivalChecks) return &r;
    // A close call: the coarse score's kernel is two inlier distances wide, so two coarse fits a few degrees
    // apart can score alike in one basin. The fine fit started at the rival tells: back at the best pose (within
    // a third of the way that makes a rival) it is the same answer, not another one.
    const RefineResult back = refine_ceres(fit.map, fit.model, r.base_from_map, ropt);
    double dm, da;
    pose_distance(back.base_from_map, res.base_from_map, dm, da);
    if (dm <= far.metres / 3 && da <= far.radians / 3) { ++res.rivals_merged; continue; }
    return &r;
  }
  return nullptr;
}

// Every run came back: the nearest distinct poses are the probes' starts; the best of them is the rival.
void rival_of_starts(const std::vector<CoarseRun>& runs, const CoarseRun& best, const FitView& fit,
                     const Distinct& far, RegistrationResult& res) {
  for (const auto& r : runs) {
    double dm, da;
    pose_distance(r.start.inverse(), best.icp.base_from_map, dm, da);
    if (!far(dm, da)) continue;
    const double sc = kernel_score(fit.plane_tree, fit.model, r.start.inverse(), fit.score_distance);
    if (sc > res.rival_score) {
      res.rival_score = sc;
      res.rival_base_from_map = r.start.inverse() * fit.map_in_plane;
      res.rival_distance = dm;
      res.rival_angle = da;
    }
  }
}
}  // namespace

void find_rival(const std::vector<CoarseRun>& runs, std::size_t best, const FitView& fit, const RefineOptions& ropt,
                const RegistrationOptions& opt, RegistrationResult& res) {
  const Distinct far = distinct_from(res, opt);
  res.score = runs[best].score;
  const std::vector<Rival> rivals = distinct_runs(runs, runs[best], fit, far);
  const Rival* rival = first_rival(rivals, fit, ropt, opt, far, res);
  res.rival_score = -1;
  if (rival) {
    res.rival_score = rival->score;
    res.rival_base_from_map = rival->base_from_map;
    res.rival_distance = rival->distance;
    res.rival_angle = rival->angle;
  } else {
    rival_of_starts(runs, runs[best], fit, far, res);
  }
  res.rival_score = std::max(0.0, res.rival_score);
  res.margin = res.score - res.rival_score;
}

}  // namespace cellmap::robot
