#include "register_node.hpp"

#include <fmt/format.h>

#include <cmath>

#include "frames.hpp"
#include "joint_fit.hpp"
#include "see_through.hpp"
#include "verdict.hpp"

#include <spdlog/spdlog.h>

namespace cellmap::robot {

NodeSpec RegisterNode::spec() {
  return NodeSpec("robot.register", "Register the robot's model cloud into the map from a seed (ICP + Ceres)")
      .describe(
          "Crops the map to a sphere around the seed; scores an x/y/yaw grid of poses around the seed (and each "
          "yaw restart) against a voxel occupancy of the crop; runs a robust point-to-plane ICP (own k-d tree) of "
          "the map points onto the robot cloud from the best few (or, search=false, from the seed and each yaw "
          "restart), keeps the run with the highest inlier ratio, then refines it with Ceres (point-to-plane residuals, Huber loss, rotation on "
          "EigenQuaternionManifold) and estimates the 6x6 covariance with ceres::Covariance. The output "
          "`transform` maps MAP points into the ROBOT BASE frame: p_base = transform * p_map (source_frame = "
          "the map cloud's frame, target_frame = the robot cloud's frame); its inverse is the base's pose in "
          "the map. With `support`, the surface under the seed's base is found first and fixes z, roll and pitch (a "
          "prior in the refinement); that surface and everything below it take no part in the fit. The winner is "
          "compared with the best distinct rival pose (> doubt_distance or doubt_angle away, from the other starts "
          "and from ICP probes around the winner; a rival within min_margin is first refined itself, and one the fine "
          "fit brings back to the best pose is the same answer, counted in rivals_merged); a margin below "
          "min_margin is a doubtful fit. Fails when the "
          "inlier ratio is below min_fitness, the RMSE above max_rmse, or (on_doubt: fail) the fit is doubtful. With "
          "`scans`, a fit whose robot stands where the frames saw through it (max_seen_through), or to a map whose "
          "frames disagree beyond their noise (max_disagreement, max_disagreement_ratio) or in a way a bias of the range "
          "explains (max_range_share), is doubtful too.")
      .input(kMap, "the map cloud (e.g. the headset's), in the map frame", Role::Map)
      .input(kRobot, "the robot's sampled cloud with normals, in its base frame (robot.model)",
             Role::RobotSurface)
      .input(kSeed, "the seed pose (robot.seed): base -> map, or its inverse", Role::Seed)
      .input(kModel, "the posed robot (robot.model): the support is looked for under its "
                     "base link and the links fixed below it (without geometry there, under the robot cloud's lowest "
                     "point)",
             Role::Robot)
      .input(kScans, "the depth frames' rays, in the map frame (mapping.depth_fuser): the fit is doubtful where "
                     "they passed through the posed robot (max_seen_through), or when the frames disagree "
                     "(max_disagreement)")
      .output(kTransform, "map -> robot base: p_base = transform * p_map", Role::MapToBase)
      .output(kQuality, "fitness, rmse, covariance (36, row-major), score, rival_score, margin, "
                        "doubtful: for robot.write_pose")
      // What the editor's panel shows; a 1-sigma doubt above 10 mm or 1 degree asks for a look at the fit.
      .figure("fitness", "fitness")
      .figure("rmse", "rmse", "mm", 1e3, 1)
      .doubt("sigma_translation", "σ position", "mm", 1e3, 1, 10)
      .doubt("sigma_rotation_deg", "σ rotation", "°", 1, 2, 1)
      .figure("seed_offset", "seed offset", "m")
      .figure("seed_offset_deg", "seed offset", "°", 1, 1)
      .figure("seen_through", "seen through", "%", 100, 2)
      .figure("map_disagreement", "frames disagree", "mm", 1e3, 1)
      .figure("map_range_share", "of it a range bias", "%", 100, 0);
}

void RegisterNode::params(ParamBinder& b) {
  const auto search = [this] { return opt_.search; };
  // With map: mesh, the preset's values stand unless the graph sets the parameter.
  const auto unless_preset = [this](ParamBinding& p) {
    bool& set = preset_overridden_.emplace_back(false);
    p.mark_set(set).when([this, &set] { return !mesh_ || set; });
  };
  b.choice("map", [this](const std::string& m) {
     mesh_ = m == "mesh";
     if (!mesh_) return;
     apply_mesh_preset(opt_, 0.02);
     // The mesh's field moves a link's faces by centimetres: right models of the corpus read up to 5.4 deg off at
     // 16 sigma on 1-3 cm meshes, so the joint values are read there, not judged.
     max_joint_offset_ = M_PI;
     max_joint_shift_ = 10;  // the TIAGo's torso lift read 22 mm off, at 8.6 sigma, on its riser's mesh
   }, "depth", {"depth", "mesh"})
      .describe("what the map was made from. mesh (a spatial mapping mesh: coarse triangles, a smooth "
                "error field) changes these defaults: inlier_distance 0.02, max_rmse 0.014, "
                "refine_distance 0.03, loss_scale 0.01, correlation_cell 0.12, support_clearance 0.025, "
                "map_error 0.02, surface_inset false, max_fit_turn_sigma 2, max_joint_offset 180, max_joint_shift 10; a "
                "parameter set explicitly still wins");
  b.real("crop_radius", opt_.crop_radius, 0).range(0, 100).with_unit("m")
      .describe("map points farther than this from the seed are ignored; 0: the robot cloud's reach "
                "from its base plus crop_margin");
  b.real("crop_margin", opt_.crop_margin, 0.4).range(0, 10).with_unit("m").describe("see crop_radius");
  b.vector("yaw_restarts", [this](const std::vector<double>& v) {
     for (double d : v) opt_.yaw_restarts.push_back(d * M_PI / 180.0);
   }, {}).range(-180, 180).with_unit("deg")
      .describe("extra start yaws about the seed's z axis (the seed itself is always tried); the "
                "best inlier ratio wins");
  b.boolean("search", opt_.search, true)
      .describe("before ICP, score every pose on an x/y/yaw grid around the seed (and each yaw "
                "restart) against a voxel occupancy of the map and start ICP from the best few");
  b.real("search_radius", opt_.grid.radius, 0.35).range(0, 5).with_unit("m")
      .describe("search: horizontal offsets tried around the seed")
      .when(search);
  b.real("search_step", opt_.grid.step, 0.05).range(0.005, 1).with_unit("m").describe("search: grid step")
      .when(search);
  b.real("search_yaw", [this](double d) { opt_.grid.yaw = d * M_PI / 180.0; }, 35).range(0, 180).with_unit("deg")
      .describe("search: yaw offsets tried around the seed, both ways")
      .when(search);
  b.real("search_yaw_step", [this](double d) { opt_.grid.yaw_step = d * M_PI / 180.0; }, 5).range(0.1, 90).with_unit("deg").describe("search: yaw step")
      .when(search);
  b.integer("search_candidates", opt_.grid.candidates, 3).range(1, 50)
      .describe("search: distinct best poses refined by ICP; the best inlier ratio wins")
      .when(search);
  b.boolean("upright", opt_.coarse.upright, true)
      .describe("coarse ICP estimates x y z and the turn about the mount's axis only (a gravity-aligned map; the "
                "robot standing, hanging or on a wall); the Ceres refinement is always 6-DoF");
  b.integer("coarse_points", opt_.coarse_points, 3000).range(100, 1000000)
      .describe("map points the coarse ICP uses");
  b.real("coarse_max_distance", opt_.coarse.max_distance_start, 0.10).range(0.001, 5).with_unit("m")
      .describe("coarse correspondence bound at the first iteration");
  b.real("coarse_min_distance", opt_.coarse.max_distance_end, 0.02).range(0.001, 5).with_unit("m")
      .describe("coarse correspondence bound after annealing")
      .check([this] { return opt_.coarse.max_distance_end <= opt_.coarse.max_distance_start; },
             "coarse_min_distance is larger than coarse_max_distance");
  b.integer("coarse_iterations", opt_.coarse.max_iterations, 40).range(1, 1000).describe("coarse ICP iteration cap");
  unless_preset(b.real("refine_distance", opt_.refine.max_distance, 0.02).range(0.001, 1).with_unit("m")
      .describe("Ceres correspondence bound"));
  unless_preset(b.real("loss_scale", opt_.refine.loss_scale, 0.005).range(1e-5, 1).with_unit("m").describe("Huber loss threshold"));
  b.integer("refine_rounds", opt_.refine.outer_iterations, 4).range(1, 100)
      .describe("Ceres solves, re-associating correspondences between them");
  unless_preset(b.real("inlier_distance", opt_.inlier_distance, 0.01).range(1e-4, 1).with_unit("m")
      .describe("pairs closer than this are inliers for fitness and RMSE"));
  b.real("min_fitness", opt_.min_fitness, 0.2).range(0, 1)
      .describe("fail when fewer robot-cloud points than this share have a map point within "
                "inlier_distance (hidden robot parts lower it)");
  unless_preset(b.real("max_rmse", opt_.max_rmse, 0.007).range(0, 1).with_unit("m")
      .describe("fail when the point-to-plane RMSE of the inliers is above this; the inliers' RMSE cannot "
                "pass inlier_distance and is 0.58 of it when the map's noise spreads the residuals evenly "
                "over the bound, so keep it near 0.7 inlier_distance"));
  b.boolean("support", opt_.support, true)
      .describe("find the surface the robot stands on under the seed; it fixes z, roll and pitch, and "
                "it and everything below it leave the fit");
  unless_preset(b.real("support_clearance", opt_.support_clearance, 0.015).range(0, 0.2).with_unit("m")
      .describe("support: map points this close above the surface, and robot points this close to the "
                "base's underside, take no part in the fit"));
  b.real("max_support_gap", opt_.max_support_gap, 0.005).range(0, 1).with_unit("m")
      .describe("support: when the robot's own points, fitted without the support, put its base farther than this "
                "from the fit held on the surface found under it (either way) and more than max_support_gap_sigmas "
                "of that height's sigma, it stands on something its URDF does not hold (a plate, a riser, wheels): the "
                "surface is left out of the fit, with a warning. On a mesh the sigma holds the mesh's field "
                "(map_error), which a few cm stay within; left out there, it is a doubt. Metrics support_gap, "
                "support_gap_sigma, support_left_out");
  b.real("max_support_gap_sigmas", opt_.max_support_gap_sigmas, 4).range(0, 100).describe("see max_support_gap");
  unless_preset(b.boolean("surface_inset", opt_.surface_inset, true)
      .describe("with a support: the refinement also estimates how far the map's surfaces lie inside "
                "the true ones (the long-throw range bias pushes the robot's faces and the plane it "
                "stands on away from the sensor alike), so the base sits on the true surface"));
  unless_preset(b.real("map_error", opt_.map_error, 0.005).range(0, 1).with_unit("m")
      .describe("RMS error of the map itself at the robot (the long-throw sensor's range bias, ~5 mm; a "
                "spatial mesh's smooth error field): no residual shows it, so it is added to the "
                "covariance"));
  unless_preset(b.real("correlation_cell", opt_.refine.correlation_cell, 0.05).range(0.001, 1).with_unit("m")
      .describe("residuals within a cell of this side count as one observation in the covariance "
                "(a mesh: its triangle edge)"));
  b.real("min_margin", opt_.min_margin, 0.02).range(0, 1)
      .describe("doubtful when the best pose's score (share of robot points with a map point within "
                "2 inlier_distance) beats the best distinct rival's by less than this");
  unless_preset(b.real("max_fit_turn_sigma", [this](double d) { opt_.max_fit_turn_sigma = d * M_PI / 180.0; }, 0.4)
      .range(0.001, 180).with_unit("deg")
      .describe("doubtful when the fit alone (its covariance before map_error) pins the base's turn about some axis "
                "only to more than this, 1 sigma: the robot's shape, as posed, is near-symmetric about it (a rounded "
                "arm folded over its round base); metric fit_turn_sigma_deg (mesh: 2)"));
  b.real("doubt_distance", opt_.doubt_distance, 0.03).range(0.001, 1).with_unit("m")
      .describe("a rival is at least this far from the best pose ...");
  b.real("doubt_angle", [this](double d) { opt_.doubt_angle = d * M_PI / 180.0; }, 3).range(0.01, 90).with_unit("deg").describe("... or turned this much");
  b.choice("on_doubt", fail_on_doubt_, "fail", {{"fail", true}, {"warn", false}})
      .describe("a doubtful fit fails the node (one line naming both poses, their scores and what to "
                "do), or, warn, proceeds with `doubtful` = 1 in the run report");
  b.real("max_disagreement", max_disagreement_, 0.0026).range(0, 1).with_unit("m")
      .describe("with scans from an aligned walk (mapping.depth_fuser align: joint): doubtful when the frames "
                "disagree about the surfaces they share by more than this, RMS, beyond what their own noise "
                "explains (the map is blurred by a sensor error the fuser did not model, a range bias of another "
                "form than its field; no fit to it can be vouched for); 1: never");
  b.real("max_range_share", max_range_share_, 0.15).range(0, 1)
      .describe("with scans from an aligned walk: doubtful, too, when a bias of the range alone would explain more "
                "than this share of the frames' disagreement (as a variance): the fuser's field over the image cannot "
                "hold such a bias (a time-of-flight camera's wiggling error) and takes a wrong share of it; a fuser "
                "that took a table of the range off (mapping.depth_fuser range_table_share or range_table_moves) "
                "hands on 0; 1: never");
  b.real("max_disagreement_ratio", max_disagreement_ratio_, 1.3).range(0, 1000)
      .describe("with scans from an aligned walk: doubtful, too, when that disagreement is more than this many "
                "times the frames' own noise about their surfaces (the same blur on a less noisy sensor, or one "
                "too small for max_disagreement on this one); 1000: never");
  unless_preset(b.real("max_joint_offset", [this](double d) { max_joint_offset_ = d * M_PI / 180.0; }, 0.3)
      .range(0, 180)
      .with_unit("deg")
      .describe("doubtful when the map shows a revolute joint more than this off the value the robot model was "
                "posed at, and more than joint_offset_sigmas of its sigma (the fit linearised once more with every "
                "joint free: a joint value that is not the robot's turns the links beyond it, and the rigid fit "
                "splits the difference); metrics joint_offset_deg, joint_offset_joint; 180: never (mesh: 180)"));
  unless_preset(b.real("max_joint_shift", max_joint_shift_, 0.005).range(0, 10).with_unit("m")
      .describe("the same for a prismatic joint (a lift, a linear axis); 10: never (mesh: 10)"));
  b.real("joint_offset_sigmas", joint_offset_sigmas_, 6).range(0, 100)
      .describe("a joint offset counts only beyond this many of its sigmas (the map's error correlated over "
                "correlation_cell); right models read up to 4.4 on the live demo's first 13 frames, a walk seen "
                "from one side");
  b.real("max_seen_through", max_seen_through_, 0.03).range(0, 1)
      .describe("with scans: doubtful when more than this share of the robot's surface samples stands where a "
                "ray passed through to a point at least 5 cm beyond, with no map point within 2 cm (the posed "
                "model is not the robot the frames saw: its joint values, its URDF, or the fit); 1: never");
}

std::optional<double> RegisterNode::foot_height(const RobotModel& model, const std::string& cloud_frame) {
  if (model.base_frame != cloud_frame)
    throw Error("robot.register: input 'model' is in frame '" + model.base_frame + "', the robot cloud in '" +
                cloud_frame + "': wire the same robot.model into both");
  return foot_point(model);
}

namespace {
// What the frames say about the map and the model comes before a rival's doubt: a rival of a wrong model, or in a
// blurred map, is moot.
void doubt_first(RegistrationResult& r, const std::string& why) {
  r.doubt = r.doubtful ? why + "; and " + r.doubt : why;
  r.doubtful = true;
}
}  // namespace

void RegisterNode::check_against_scans(Context& ctx, const ScanSet& scans, const PointCloud& map, const PointCloud& robot,
                                     RegistrationResult& r, std::vector<std::pair<std::string, MetricValue>>& figures) {
  const SeenThrough st = seen_through(robot, r.base_from_map.inverse(), scans, map, ctx.threads());
  figures.emplace_back("seen_through", st.share());
  figures.emplace_back("seen_through_samples", static_cast<std::int64_t>(st.seen_through));
  figures.emplace_back("seen_through_rays", static_cast<std::int64_t>(st.rays));
  if (scans.disagreement >= 0) figures.emplace_back("map_disagreement", scans.disagreement);
  if (scans.range_share >= 0) figures.emplace_back("map_range_share", scans.range_share);
  // Read against the frames' own noise as well: a sensor twice as noisy spreads the frames' surfaces twice as far
  // apart on a right map, while a blur of a bias the fuser did not model stands out of the noise at any level.
  const bool over_noise = disagrees_over_noise(scans);
  if (scans.disagreement > max_disagreement_ || over_noise) {
    const std::string bound =
        scans.disagreement > max_disagreement_
            ? fmt::format("max_disagreement {:.1f} mm", 1e3 * max_disagreement_)
            : fmt::format("{:.2f} times their own noise of {:.1f} mm RMS, max_disagreement_ratio {:.2f}",
                          scans.disagreement / scans.noise, 1e3 * scans.noise, max_disagreement_ratio_);
    const std::string why = fmt::format(
        "the depth frames disagree by {:.1f} mm RMS about the surfaces they share beyond what their noise explains "
        "({}): the map is blurred by a sensor error the fuser did not take off, most likely "
        "a range bias of another form than its field (mapping.depth_fuser's range_calibration says whether the "
        "floor fitted one), so the robot's surface in it is not where the robot is, to a few millimetres",
        1e3 * scans.disagreement, bound);
    doubt_first(r, why);
    // Said when the run stops, not in the pose file of a run that went on with it.
    doubt_advice_ = ". To go on with the fit flagged as doubtful, set on_doubt: warn (the cell's params); a known "
                    "radial bias can be given instead (calibrate_range: off with range_offset and range_edge)";
  } else if (scans.range_share > max_range_share_) {
    doubt_first(r, fmt::format("a bias of the range alone would explain {:.0f}% of what the depth frames disagree "
                               "about (max_range_share {:.0f}%): the fuser's field over the image cannot hold such a "
                               "bias (a time-of-flight camera's wiggling error) and took a wrong share of it off, so "
                               "the robot's surface in the map is not where the robot is, to a few millimetres",
                               100 * scans.range_share, 100 * max_range_share_));
    doubt_advice_ = ". The fuser takes such a bias off where the walk tells it from its field (mapping.depth_fuser "
                    "range_table_share; its log says why not): walk at more than one distance from the cell. To go on "
                    "with the fit flagged as doubtful, set on_doubt: warn (the cell's params); align: none maps without "
                    "the alignment's field";
  }
  if (st.share() <= max_seen_through_) return;
  const std::string why = fmt::format(
      "{:.0f}% of the robot's surface ({} of {} samples, around ({:.2f}, {:.2f}, {:.2f}) m in '{}') stands where the "
      "depth frames saw through it to the room behind (max_seen_through {}): the robot model is not posed as the "
      "robot stands. Are its joint values (robot.model joints, new-cell --joint) and its URDF the robot's?",
      100 * st.share(), st.seen_through, st.samples, st.centre.x(), st.centre.y(), st.centre.z(), robot.frame,
      max_seen_through_);
  doubt_first(r, why);
}

bool RegisterNode::disagrees_over_noise(const ScanSet& scans) const {
  return scans.noise > 0 && scans.disagreement > max_disagreement_ratio_ * scans.noise;
}

bool RegisterNode::blurred(const ScanSet& scans) const {
  return scans.disagreement > max_disagreement_ || disagrees_over_noise(scans) || scans.range_share > max_range_share_;
}

void RegisterNode::check_joints(Context& ctx, const RobotModel& model, const PointCloud& map, bool judge,
                                RegistrationResult& r, std::vector<std::pair<std::string, MetricValue>>& figures) {
  JointFitOptions jo;
  jo.correlation_cell = opt_.refine.correlation_cell;
  if (mesh_) jo.max_distance = opt_.refine.max_distance, jo.loss_scale = opt_.refine.loss_scale;
  jo.hold_tilt = r.support;  // a support left out is no support (registration's check_support_gap)
  const auto offsets = joint_offsets(model, map, r.base_from_map, jo);
  const JointOffset* worst = nullptr;  // the revolute joint farthest off in its own sigmas
  std::string off, values;
  for (const auto& o : offsets) {
    const double unit = o.prismatic ? 1e3 : 180 / M_PI;
    ctx.log().debug("robot.register: joint '{}': the map shows it {:+.3f} {} off the value given (1 sigma {:.3f}, "
                    "{} pairs)", o.joint, unit * o.offset, o.prismatic ? "mm" : "deg", unit * o.sigma, o.pairs);
    if (!o.prismatic && (!worst || std::abs(o.offset) * worst->sigma > std::abs(worst->offset) * o.sigma)) worst = &o;
    const double bound = o.prismatic ? max_joint_shift_ : max_joint_offset_;
    if (std::abs(o.offset) <= bound || std::abs(o.offset) <= joint_offset_sigmas_ * o.sigma) continue;
    off += fmt::format("{}'{}' {:+.2f} {} (1 sigma {:.2f})", off.empty() ? "" : ", ", o.joint, unit * o.offset,
                       o.prismatic ? "mm" : "deg", unit * o.sigma);
    values += fmt::format(" --joint {}={:.4f}", o.joint, model.joints.at(o.joint) + o.offset);
  }
  if (worst) {
    figures.emplace_back("joint_offset_deg", worst->offset * 180 / M_PI);
    figures.emplace_back("joint_offset_sigma_deg", worst->sigma * 180 / M_PI);
    figures.emplace_back("joint_offset_joint", worst->joint);
  }
  if (off.empty() || !judge) return;
  doubt_first(r, fmt::format(
      "the robot's links stand off the map where its joint values put them: the map shows {} off the values given "
      "(max_joint_offset {:.2f} deg, max_joint_shift {:.1f} mm, beyond {:.0f} sigma), so the fit, of one rigid "
      "robot, split the difference and its base is not where the robot is. Are the joint values the robot's as it "
      "stood during the walk (robot.model joints, new-cell --joint; the map reads them at least as far as{})?",
      off, max_joint_offset_ * 180 / M_PI, 1e3 * max_joint_shift_, joint_offset_sigmas_, values));
}

void RegisterNode::initialize() { opt_.coarse.anneal_iterations = std::max(1, opt_.coarse.max_iterations / 2); }

void RegisterNode::run(Context& ctx) {
  auto map = ctx.input(kMap);
  auto robot = ctx.input(kRobot);
  auto seed_in = ctx.input(kSeed);
  const auto scans = ctx.input(kScans);
  doubt_advice_.clear();
  if (scans && scans->frame != map->frame)  // before the fit: a wiring error should not wait for it
    throw Error(fmt::format("robot.register: the scans are in frame '{}', the map in '{}': wire the scans the map "
                            "was made with", scans->frame, map->frame));
  const Eigen::Isometry3d seed = base_from_map(*seed_in, map->frame, kSeed.name()).inverse();
  const std::string& seed_base = seed_in->source_frame == map->frame ? seed_in->target_frame : seed_in->source_frame;
  if (seed_base != robot->frame)
    throw Error("robot.register: the seed is the pose of '" + seed_base + "', the robot cloud is in '" + robot->frame +
                "': wire the same robot (robot.model) into robot.seed");
  RegistrationOptions opt = opt_;
  if (auto model = ctx.input(kModel)) {
    opt.foot_height = foot_height(*model, robot->frame);
    if (!opt.foot_height)
      ctx.log().warn("robot.register: neither the base link '{}' nor a link fixed to it has geometry: the support "
                     "is looked for under the robot's lowest point (robot.model's base_frame names the link the robot "
                     "stands on)",
                     model->base_frame);
  }
  opt.threads = ctx.threads();
  opt.progress = [&ctx](double f) { ctx.progress(f); };
  RegistrationResult r = register_robot(*map, *robot, seed, opt);
  if (r.support_left_out && !opt.doubt_without_support)  // else the doubt says it
    ctx.log().warn("robot.register: {}, so it stands on something its URDF does not hold (a plate, a riser, "
                   "wheels): that surface is left out of the fit; add what the robot stands on to its URDF (its "
                   "base link or a link fixed to it) to have it hold the base's height and tilt",
                   support_gap_clause(r));
  // Each doubt goes before those found already: what the frames say of the map and the model before what the
  // map says of the joint values, and both before a rival's.
  std::vector<std::pair<std::string, MetricValue>> seen;
  // A map the frames blur shows the links off wherever the blur put them (Table I's bias: the KR 5's elbow 1.6 deg
  // off the values it stood at), so its joint values are read, not judged.
  if (auto model = ctx.input(kModel); model && r.ok)
    check_joints(ctx, *model, *map, !(scans && blurred(*scans)), r, seen);
  if (scans && r.ok) check_against_scans(ctx, *scans, *map, *robot, r, seen);
  const double sigma_t = std::sqrt(r.covariance.bottomRightCorner<3, 3>().trace());
  const double sigma_r = std::sqrt(r.covariance.topLeftCorner<3, 3>().trace()) * 180.0 / M_PI;
  std::vector<std::pair<std::string, MetricValue>> figures = {
      {"crop_points", static_cast<std::int64_t>(r.crop_points)},
      {"fitness", r.fitness},
      {"rmse", r.rmse},
      {"iterations", static_cast<std::int64_t>(r.iterations)},
      {"support", static_cast<std::int64_t>(r.support)},
      {"support_points", static_cast<std::int64_t>(r.support_points)},
      {"surface_inset", r.inset},
      {"support_gap", r.support_gap},
      {"support_gap_sigma", r.support_gap_sigma},
      {"support_left_out", static_cast<std::int64_t>(r.support_left_out)},
      {"fit_turn_sigma_deg", r.fit_turn_sigma * 180.0 / M_PI},
      {"score", r.score},
      {"rival_score", r.rival_score},
      {"margin", r.margin},
      {"rival_distance", r.rival_distance},
      {"rival_angle_deg", r.rival_angle * 180.0 / M_PI},
      {"rivals_merged", static_cast<std::int64_t>(r.rivals_merged)},
      {"doubtful", static_cast<std::int64_t>(r.doubtful)},
  };
  figures.insert(figures.end(), seen.begin(), seen.end());
  if (r.doubtful) figures.emplace_back("doubt", r.doubt);  // the reason, in the run report and the pose file
  for (const auto& [k, v] : figures) ctx.metric(k, v);
  if (!r.ok) throw Error("robot.register: " + r.failure);
  if (r.doubtful && fail_on_doubt_) throw Error("robot.register: " + r.doubt + doubt_advice_);
  if (r.doubtful) ctx.log().warn("robot.register: {} (on_doubt: warn, so the run goes on)", r.doubt);
  ctx.metric("correspondences", static_cast<std::int64_t>(r.correspondences));
  ctx.metric("restart_yaw_deg", r.restart_yaw * 180.0 / M_PI);
  ctx.metric("starts", static_cast<std::int64_t>(r.starts));
  ctx.metric("search_score", r.search_score);
  const std::vector<double> cov(r.covariance.data(), r.covariance.data() + 36);  // symmetric: row = column major
  ctx.metric("covariance", cov);
  ctx.metric("sigma_translation", sigma_t);
  ctx.metric("sigma_rotation_deg", sigma_r);
  const Eigen::Isometry3d pose = r.base_from_map.inverse();
  const Eigen::Isometry3d correction = seed.inverse() * pose;
  // The one line a user reads to judge the fit: where, how sure (map_error included), and against what rival.
  ctx.log().info("robot.register: base at ({:.3f}, {:.3f}, {:.3f}) m yaw {:.1f} deg, 1 sigma {:.1f} mm / {:.2f} deg, "
                 "fitness {:.2f}, score {:.3f} against the best rival's {:.3f}",
                 pose.translation().x(), pose.translation().y(), pose.translation().z(),
                 std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) * 180.0 / M_PI, 1e3 * sigma_t, sigma_r,
                 r.fitness, r.score, r.rival_score);
  ctx.metric("seed_offset", correction.translation().norm());
  ctx.metric("seed_offset_deg", Eigen::AngleAxisd(correction.linear()).angle() * 180.0 / M_PI);

  auto quality = std::make_shared<MetricReport>();
  quality->values = figures;
  quality->values.emplace_back("covariance", cov);
  quality->values.emplace_back("sigma_translation", sigma_t);
  quality->values.emplace_back("sigma_rotation_deg", sigma_r);
  ctx.output(kQuality, std::move(quality));

  auto out = std::make_shared<RigidTransform>();
  out->transform = r.base_from_map;
  out->source_frame = map->frame;
  out->target_frame = robot->frame;
  ctx.output(kTransform, std::move(out));
}

}  // namespace cellmap::robot
