#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "grid_search.hpp"
#include "icp.hpp"
#include "refine.hpp"
#include "support.hpp"

namespace cellmap::robot {

struct RegistrationOptions {
  double crop_radius = 0;         // m around the seed; 0: the robot cloud's reach from its base + crop_margin
  double crop_margin = 0.4;       // m
  int coarse_points = 3000;       // map points the coarse ICP uses (a fixed-seed random subset of the crop)
  std::vector<double> yaw_restarts;  // rad, offsets about the seed's z axis tried besides 0
  double inlier_distance = 0.01;  // m: fitness and RMSE count pairs closer than this
  double min_fitness = 0.2;       // fail below this inlier ratio
  // m: fail above this RMSE. The inliers' RMSE is bounded by inlier_distance and sits at 0.58 of it when the
  // noise is wider than the bound (the demo's raw-depth maps: 5.7-6.0 mm at 1 cm, which 6 mm refused by chance).
  double max_rmse = 0.007;
  bool search = true;             // grid search over x, y, yaw before ICP (else ICP from the starts directly)
  bool support = true;            // find the surface under the base: it fixes z, roll and pitch
  // m, base frame: the height of the base's underside, where the base link and the links fixed below it spread
  // (robot.register's `model`, foot_point); unset: the robot cloud's lowest point.
  std::optional<double> foot_height;
  bool doubt_without_support = false;  // no support found is a doubt (a mesh map: its field is then unchecked)
  double support_clearance = 0.015;  // m: map points this close above the support (or below it) and robot points
                                     // this close to the base's underside take no part in the fit
  bool support_prior = true;      // the plane holds z, roll and pitch in the refinement too (else: only the search)
  // The robot's own points, fitted without the support prior, put its base off the support found under it by more
  // than max_support_gap (m, either way) and more than max_support_gap_sigmas of that height's sigma: it stands on
  // something its URDF does not hold (a plate, a riser, wheels), and the prior would pull it into the surface. The
  // support is then left out of the fine fit (on a mesh map, where a fit without a support is a doubt, a doubt).
  double max_support_gap = 0.005;
  double max_support_gap_sigmas = 4;
  bool level = true;              // the tilt prior pulls the base's z axis to the map's z (gravity), not the plane's
                                  // (a robot standing or hanging; one on a wall or a tilted mount is held to its
                                  // plane)
  double support_sigma_height = 0.002;  // m, floor of the support prior's height sigma
  double support_sigma_tilt = 0.002;    // rad, floor of its tilt sigma
  SupportOptions support_search;
  double map_error = 0.005;       // m, RMS error of the map itself at the robot (a smooth field a fit cannot see:
                                  // the long-throw range bias, ~5 mm; a spatial mesh's field); added to the covariance
  // The map's own error moves the robot and the surface it stands on alike (a range bias), so it is no part of the
  // gap between them (max_support_gap); false (a mesh's field): it is, at map_error.
  bool map_error_common = true;
  double doubt_distance = 0.03;   // m: a rival pose is one this far from the best ...
  double doubt_angle = 0.0524;    // rad (3°): ... or turned this much
  double min_margin = 0.02;       // doubtful when the best score beats the rival's by less than this
  // rad: doubtful when the fit alone (its own covariance, before map_error) pins the base's turn about some axis
  // only to more than this, 1 sigma: a robot whose shape, as posed, is near-symmetric about that axis (a rounded
  // arm folded over its round base) turns there on a few millimetres of map error. Between what the corpus
  // measured: the Jaco folded over its base 0.48-0.74 deg, every other robot at most 0.31 deg (depth maps).
  double max_fit_turn_sigma = 0.4 * M_PI / 180.0;
  double probe_distance = 0.06;   // m: ICP is restarted this far from the best pose (x, y) to look for rivals
  double probe_angle = 0.14;      // rad (8°): ... and turned this much both ways
  bool surface_inset = true;      // refine.surface_inset (the long-throw range bias), with the support prior only
  SearchOptions grid;
  CoarseOptions coarse;
  RefineOptions refine;
  int threads = 1;
  std::function<void(double)> progress;  // optional, 0..1
};

struct RegistrationResult {
  Eigen::Isometry3d base_from_map = Eigen::Isometry3d::Identity();  // p_base = base_from_map * p_map
  Eigen::Matrix<double, 6, 6> covariance = Eigen::Matrix<double, 6, 6>::Zero();
  bool covariance_ok = false;
  double fitness = 0;  // share of robot-cloud points with a map point within inlier_distance
  double rmse = 0;     // m, point-to-plane, over map points within inlier_distance of the robot cloud
  int iterations = 0;  // coarse (best restart) + Ceres
  int coarse_iterations = 0;
  double restart_yaw = 0;  // rad, yaw of the winning ICP start relative to the seed
  int starts = 0;          // ICP runs
  double search_score = 0; // grid score of the winning start
  std::size_t crop_points = 0;
  std::size_t correspondences = 0;
  bool support = false;           // the support plane was found and used
  Eigen::Vector3d support_normal = Eigen::Vector3d::UnitZ();
  double support_offset = 0;      // normal·p = offset in the map
  std::size_t support_points = 0;
  double score = 0;               // the winner's score (robot points with a map point within 2x inlier_distance)
  double rival_score = 0;         // the best distinct rival's score
  double margin = 0;              // score - rival_score
  Eigen::Isometry3d rival_base_from_map = Eigen::Isometry3d::Identity();
  double rival_distance = 0, rival_angle = 0;  // m, rad from the winner
  int rivals_merged = 0;          // close rivals the fine fit, started there, brought back to the best pose
  double inset = 0;               // m, the surface inset the refinement estimated (surface_inset)
  // With the support prior: how far above the fit held on the support the robot's own points put its base along the
  // support's normal when the prior is left out (m; a robot on something its URDF does not hold, a plate or
  // wheels, stands off the surface found under it), and that height's sigma in the fit without it. Both 0: not
  // measured (no support prior, or the robot's points alone do not pin its pose, and the support stays).
  double support_gap = 0, support_gap_sigma = 0;
  bool support_left_out = false;  // the gap was beyond both bounds: the fine fit is the one without the support
  // rad, 1 sigma: the fit alone's widest turn (the rotation block of its covariance before map_error; its largest
  // eigenvalue), and about which axis, base frame
  double fit_turn_sigma = 0;
  Eigen::Vector3d fit_turn_axis = Eigen::Vector3d::UnitZ();
  bool doubtful = false;          // margin below min_margin (ok stays true; the caller decides)
  std::string doubt;              // the one-line explanation when doubtful
  double seconds_prepare = 0, seconds_search = 0, seconds_icp = 0, seconds_refine = 0;  // wall time per stage
  bool ok = false;
  std::string failure;  // why ok is false
};

// Finds the robot in the map: `robot` is the robot's sampled cloud with normals in its base frame, `seed` the
// base's pose in the map (p_map = seed * p_base). Crop around the seed, coarse ICP from each yaw restart,
// Ceres refinement of the best, then the quality checks. Throws Error for unusable input (empty clouds,
// no normals, non-finite values); a poor fit is reported through ok/failure.
RegistrationResult register_robot(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
                                  const RegistrationOptions& opt);

// The settings the spatial-mesh maps want (the mesh's triangles are coarse and its error is a smooth field of
// `mesh_error` RMS): wider inlier and correlation bounds, the field in the covariance.
void apply_mesh_preset(RegistrationOptions& opt, double mesh_error);

// The score poses are compared by: the mean over robot points of max(0, 1 - (d / distance)²), d the distance
// to the nearest map point. Smooth, so a pose a little off scores a little less, not the same.
double kernel_score(const KdTree& map_tree, const ModelIndex& model, const Eigen::Isometry3d& base_from_map,
                    double distance);

// Fitness and RMSE as register_robot defines them, for a given base_from_map.
void score_fit(const std::vector<Eigen::Vector3f>& crop, const KdTree& crop_tree, const ModelIndex& model,
               const Eigen::Isometry3d& base_from_map, double inlier_distance, int threads, double& fitness,
               double* rmse);

}  // namespace cellmap::robot
