#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "depth_fuser_node.hpp"

namespace cellmap::mapping {

NodeSpec DepthFuserNode::spec() {
  return NodeSpec("mapping.depth_fuser", "Fuses posed depth frames into one cloud and per-frame scans")
      .describe(
          "Unprojects every frame (point = pose * depth * scale * ray), keeping pixels whose range from the sensor "
          "is inside [min_range, max_range] (the paper's 1 m and 3.3 m), every `stride`-th pixel of every "
          "`frame_step`-th frame, and optionally "
          "only pixels with active brightness >= min_brightness. Frames run in parallel, a chunk at a time, so "
          "memory holds the output and one chunk of pixels. With `icp`, each frame is first registered "
          "(point-to-plane, seeded by the device pose, or with `align: joint` the aligned one) against the map fused so far, frame after frame; the "
          "per-frame corrections are reported. With `align: joint`, every frame's pose is first adjusted together "
          "with all the others (point to plane on the frames that overlap it, held near the device pose at its "
          "per-frame error, the walk's leftover range bias estimated with them). The sensor's range bias is taken "
          "off every range: given once per device "
          "(`range_offset`, `range_edge`: an offset plus a term growing with the squared ray angle, the paper's "
          "Tables I-II), or estimated from the recording's own floor as a cubic field over the image "
          "(`calibrate_range`: `floor` refuses a floor that cannot tell it, `auto` then goes on uncalibrated).")
      .per_frame()
      .metric_role(Role::RangeCalibration, "live_calibration")
      .input(kDepth, "posed depth frames from a reader")
      .output(kCloud, "all frames' points in the world frame")
      .output(kScans, "one scan per frame with its sensor origin, for free-space ray casting");
}

void DepthFuserNode::params(ParamBinder& b) {
  auto& o = options_;
  const auto icp = [&o] { return o.icp; };
  b.real("min_range", o.min_range, 1.0).range(0, 100).with_unit("m").describe("nearer points are dropped");
  b.real("max_range", o.max_range, 3.3).range(0, 100).with_unit("m").describe("farther points are dropped")
      .check([&o] { return o.min_range < o.max_range; },
             [&o] { return fmt::format("max_range {} must exceed min_range {}", o.max_range, o.min_range); });
  b.integer("stride", o.stride, 1).range(1, 64).with_unit("px").describe("use every n-th row and column");
  b.integer("frame_step", frame_step_, 1).range(1, 100000)
      .describe("fuse the first frame and every n-th after it (a few frames are enough to find the robot in); "
                "the floor's fit for the range bias (calibrate_range) still reads every frame");
  b.real("min_brightness", o.min_brightness, 0).make_optional().range(0, 65535)
      .describe("drop pixels with lower active brightness; frames must have brightness images");
  b.boolean("icp", o.icp, false).describe("refine each frame's pose against the map so far");
  b.real("icp_voxel", o.icp_voxel, 0.05).range(0.005, 1).with_unit("m")
      .describe("voxel of the ICP map (surface elements are fitted over 3x3x3 voxels)").when(icp);
  b.real("icp_max_distance", o.icp_max_distance, 0.05).range(0.001, 1).with_unit("m")
      .describe("correspondence gate; at most icp_voxel").when(icp)
      .check([&o] { return o.icp_max_distance <= o.icp_voxel; }, [&o] {
        return fmt::format("icp_max_distance {} exceeds icp_voxel {}: the search covers one voxel around a point",
                           o.icp_max_distance, o.icp_voxel);
      });
  b.real("voxel", o.voxel, 0).range(0, 1).with_unit("m")
      .describe("0: the cloud holds every point; else one point per voxel of this edge, the mean of the points in "
                "it, reduced as the frames are fused: the voxel filter's result (filter.voxel_grid) when its leaf is "
                "the same, in memory that grows with the surface seen, not with the frames (a live walk)");
  // The scan parameters that give the scans points of their own, which only the reduced cloud leaves them.
  const auto with_voxel = [&o](const double& v) { return [&o, &v] { return v == 0 || o.voxel > 0; }; };
  const auto needs_voxel = [](const char* name, const double& v, const char* why) {
    return [name, &v, why] { return fmt::format("{} {} is set and voxel is 0: {}", name, v, why); };
  };
  b.real("scan_voxel", o.scan_voxel, 0).range(0, 1).with_unit("m")
      .describe("0: each scan holds every point of its frame; else one point per voxel of this edge, the mean of "
                "the frame's points in it: rays enough for a map of that resolution (coverage), at a fraction of "
                "the memory")
      .check(with_voxel(o.scan_voxel), needs_voxel("scan_voxel", o.scan_voxel,
                                                   "the cloud holds every point and the scans share them; set voxel "
                                                   "too (e.g. 0.01) for scans of their own"));
  b.real("scan_view_cell", o.scan_view_cell, 0).range(0, 10).with_unit("m")
      .describe("0: every frame's scan is kept; else a frame whose sensor stands in the same cell of this edge as an "
                "earlier frame's, looking the same way (scan_view_angle), gets an empty scan: its points still go "
                "into the cloud, but its rays are those the scans hold already, so the scans (coverage's rays) grow "
                "with the ground walked and the ways looked, not with the time a person stands or walks the same "
                "loop")
      .check(with_voxel(o.scan_view_cell), needs_voxel("scan_view_cell", o.scan_view_cell,
                                                       "the cloud is the scans' points, which an empty scan would "
                                                       "take from it; set voxel too (e.g. 0.01)"));
  b.real("scan_view_angle", o.scan_view_angle, 15).range(1, 90).with_unit("deg")
      .describe("the width of the bins a frame's view direction falls in, for scan_view_cell")
      .when([&o] { return o.scan_view_cell > 0; }, "is read only with scan_view_cell above 0");
  b.integer("icp_iterations", o.icp_iterations, 20).range(1, 200).describe("Gauss-Newton steps per frame").when(icp);
  b.integer("icp_points", o.icp_points, 3000).range(50, 1000000).with_unit("points")
      .describe("points of each frame used to register it").when(icp);
  const auto aligning = [this] { return align_ == Align::Joint; };
  auto& ao = align_options_;
  b.choice("align", align_, "none", {{"none", Align::None}, {"joint", Align::Joint}})
      .describe("joint: before fusing, adjust every frame's pose together, a small turn and shift each, so that each "
                "frame's points lie on its overlapping neighbours' surfaces, held near the device pose at its "
                "per-frame error (align_sigma_*) where the overlaps do not constrain it; with icp, each frame is "
                "then registered from its aligned pose");
  b.real("align_sigma_translation", ao.sigma_translation, 0.002).range(1e-5, 0.1).with_unit("m")
      .describe("the device's per-frame position error, per axis: how far the alignment may move a frame on its own")
      .when(aligning);
  b.real("align_sigma_rotation", ao.sigma_rotation_deg, 0.1).range(1e-4, 5).with_unit("deg")
      .describe("the device's per-frame orientation error, per axis: how far the alignment may turn a frame on its own")
      .when(aligning);
  b.integer("align_points", ao.points, 500).range(50, 100000).with_unit("points")
      .describe("points of each frame compared with its neighbours' surfaces").when(aligning);
  b.integer("align_neighbours", ao.neighbours, 6).range(1, 100).with_unit("frames")
      .describe("the frames each frame is compared with: those that overlap it most").when(aligning);
  b.integer("align_frames", ao.frames, 0).range(0, 100000000).with_unit("frames")
      .describe("0: every frame is aligned; else at most this many, spread evenly over the walk, and the range bias "
                "they show is taken off every frame: the frames not aligned keep their device pose (a cheaper "
                "alignment whose field still corrects the whole walk)")
      .when(aligning);
  b.real("range_table_share", ao.table_share, 0.15).range(0, 1)
      .describe("when a bias of the range alone (a time-of-flight camera's wiggling error, the same at every pixel) "
                "explains more than this share of the aligned frames' disagreement beyond their noise, it is taken "
                "off every frame as a table of the range (knots every 0.2 m), with the poses and the field solved "
                "with it: the field over the image cannot hold it and took a wrong share of it into the poses; "
                "below, the table is left out (unless range_table_moves takes it), since a walk that sees the robot "
                "from one side trades a bend of the range against the frames' poses; nor is it taken where the walk "
                "cannot tell it from the field (align_range_table_correlation at or above 0.93: each range seen at "
                "one row of the image); 1: never by its share (robot.register doubts a fit by max_range_share "
                "wherever it is not taken)")
      .when(aligning);
  b.real("range_table_moves", ao.table_moves, 0.005).range(0, 1).with_unit("m")
      .describe("the table is taken off too, whatever its share, when its solution would put the aligned frames' "
                "points farther than this (RMS) from the alignment's own (align_range_table_moves): a range scale "
                "error on a walk that sees the robot from one side is explained about as well either way, but only "
                "the table's places the map right (the corpus's wall cells at 0.7%: 5.4-9.7 mm apart; without a "
                "scale error at most 4.5 mm); 1: never")
      .when(aligning);
  const auto calibrating = [this] { return calibrate_ != Calibrate::Off; };
  // A 0 given with the calibration says "no bias" and is let through, so that a graph can pass both on.
  const auto not_both = [this](const char* name) {
    return [this, name] {
      return fmt::format("{} is set and calibrate_range is {}: give the bias or estimate it, not both", name,
                         calibrate_ == Calibrate::Floor ? "floor" : "auto");
    };
  };
  b.real("range_offset", given_.offset, 0).range(-0.1, 0.1).with_unit("m").mark_set(offset_set_)
      .describe("the sensor's range bias on the optical axis (measured ranges too long by this), taken off every range")
      .check([this] { return !(calibrate_ != Calibrate::Off && offset_set_ && given_.offset != 0); },
             not_both("range_offset"));
  b.real("range_edge", given_.edge, 0).range(-0.2, 0.2).with_unit("m").mark_set(edge_set_)
      .describe("extra range bias at the widest ray, growing with (ray angle / widest angle)^2; the angle is taken "
                "from the optical axis, the ray table's z")
      .check([this] { return !(calibrate_ != Calibrate::Off && edge_set_ && given_.edge != 0); }, not_both("range_edge"));
  b.real("range_scale", options_.range_scale, 0).range(-0.05, 0.05)
      .describe("the sensor's range scale error: every measured range reads too long by this share of it (a "
                "time-of-flight camera's modulation clock; the paper's Table II reads 0.27% long at 1 m and 0.32% at "
                "2 m), taken off before the bias. Given, not estimated, with any calibrate_range: a scaled floor is "
                "still a level plane, so no floor tells it, and a walk at one distance from the robot shifts it "
                "away by this share of that distance (plugins/robot/README.md)");
  b.choice("calibrate_range", calibrate_, "off",
           {{"off", Calibrate::Off}, {"floor", Calibrate::Floor}, {"auto", Calibrate::Auto}})
      .describe("estimate the range bias from this recording's floor (flat, level, seen near and far) as a cubic field "
                "over the image; floor: the run fails with what is missing when the floor cannot tell it or does not "
                "fit it; auto: then the fuser goes on uncalibrated, with a warning");
  // Not `when(calibrating)`: with the bias given, the live fusion is the batch fusion, so it holds either way.
  b.integer("final_refit_frames", final_refit_, 300).range(0, 100000000).with_unit("frames")
      .describe("a live walk (cellmap live) of at most this many frames ends with the batch fusion: the floor fitted "
                "again over every frame and all of them fused with it, the map `cellmap run` makes of the recording; "
                "a longer walk ends with the map as it was fused, frame by frame, with the estimate of the last refit "
                "(made on at least two thirds of the walk), so that its end costs a pass and not a fusion of every "
                "frame (300 frames, a minute at 5 Hz, take about 0.7 s to fuse on 2 cores). With the bias given it "
                "changes nothing: the map fused frame by frame is then the batch fusion");
  b.boolean("level_poses", level_poses_, true).when(calibrating, "is read only with calibrate_range: floor or auto")
      .describe("take each frame's height error, seen as its floor's height against the median, off its pose");
  b.vector("up", up_, {0, 1, 0}, 3)
      .describe("world up, for the floor (HoloLens world coordinates are y-up)")
      .when(calibrating, "is read only with calibrate_range: floor or auto")
      .check([this] { return up_.norm() > 0.5; }, [this] {
        return fmt::format("up [{}, {}, {}] is not a direction: give the world's up, e.g. [0, 1, 0]", up_.x(), up_.y(),
                           up_.z());
      });
}

namespace {

// Where the field is reported: the image centre and halfway from it to each edge (v grows downwards).
struct ReportPoint {
  const char* name;
  double col, row;  // fractions of the width and height
};
constexpr ReportPoint kReportPoints[] = {
    {"centre", 0.5, 0.5}, {"top", 0.5, 0.25}, {"bottom", 0.5, 0.75}, {"left", 0.25, 0.5}, {"right", 0.75, 0.5}};

}  // namespace

void DepthFuserNode::report_field(Context& ctx, const DepthSequence& seq, const BiasField& field) {
  const std::vector<Eigen::Vector2f> uv = ray_angles(seq);
  for (const auto& p : kReportPoints) {
    const std::size_t i = static_cast<std::size_t>(p.row * seq.height) * seq.width + static_cast<std::size_t>(p.col * seq.width);
    ctx.metric(fmt::format("range_bias_{}", p.name), field.at(uv[i].x(), uv[i].y()));
    ctx.metric(fmt::format("range_bias_{}_sigma", p.name), field.sigma_at(uv[i].x(), uv[i].y()));
  }
}

FloorCalibrationOptions DepthFuserNode::floor_options() const {
  FloorCalibrationOptions fo;
  fo.up = up_;
  fo.min_range = options_.min_range;
  fo.max_range = options_.max_range;
  fo.range_scale = options_.range_scale;
  return fo;
}

std::vector<float> DepthFuserNode::calibrate(Context& ctx, std::shared_ptr<const DepthSequence>& seq, FloorLevel& level) {
  const FloorCalibration c = calibrate_on_floor(*seq, floor_options(), ctx.threads());
  if (c.pixels > 0) {
    ctx.metric("floor_pixels", static_cast<std::int64_t>(c.pixels));
    ctx.metric("floor_frames", static_cast<std::int64_t>(c.frames));
    ctx.metric("floor_rms", c.rms);
    ctx.metric("floor_tilt_deg", c.tilt_deg);
    ctx.metric("floor_misfit", c.misfit);
    ctx.metric("range_change", c.change);
    ctx.metric("range_change_sigma", c.change_sigma);
  }
  if (!c.refusal.empty()) {
    if (calibrate_ == Calibrate::Floor) throw Error(fmt::format("calibrate_range floor: {}; {}", c.refusal, c.advice));
    ctx.log().warn("mapping.depth_fuser: calibrate_range auto: going on uncalibrated: {}", c.refusal);
    ctx.metric("range_calibration", fmt::format("skipped ({})", c.refusal));
    report_field(ctx, *seq, BiasField{});
    return {};
  }
  ctx.metric("range_calibration", std::string("applied"));
  ctx.metric("range_degree", static_cast<std::int64_t>(c.field.degree));
  ctx.metric("range_weakest", c.field.weakest);
  ctx.metric("range_not_determined", c.field.not_determined);
  report_field(ctx, *seq, c.field);
  if (level_poses_) {
    // The floor does not move: what its height does from frame to frame is the reported poses' height error.
    auto levelled = std::make_shared<DepthSequence>(*seq);
    double sum = 0, worst = 0;
    for (std::size_t i = 0; i < levelled->frames.size(); ++i) {
      const double e = c.frame_height_error[i];
      levelled->frames[i].camera_to_world.translation() -= e * up_.normalized();
      sum += e * e;
      worst = std::max(worst, std::abs(e));
    }
    ctx.metric("pose_height_rms", std::sqrt(sum / std::max<std::size_t>(1, levelled->frames.size())));
    ctx.metric("pose_height_max", worst);
    seq = std::move(levelled);
    level = c.level;
  }
  std::string terms;
  for (std::size_t k = 0; k < kFieldTerms; ++k)
    if (c.field.terms[k] != 0)
      terms += fmt::format("{}{} {:.2f} ± {:.2f}", terms.empty() ? "" : ", ", field_term_name(k),
                           c.field.terms[k] * 1000, std::sqrt(c.field.covariance(k, k)) * 1000);
  ctx.log().info("mapping.depth_fuser: range bias from the floor, degree {} (mm at the widest ray): {}; its least "
                 "determined component {}; not determined by this walk: {} ({} pixels in {} frames, residual {:.1f} mm, misfit {:.1f} mm, tilt {:.2f} deg)",
                 c.field.degree, terms, c.field.weakest, c.field.not_determined, c.pixels, c.frames, c.rms * 1000, c.misfit * 1000, c.tilt_deg);
  return c.field.per_pixel(*seq);
}

std::shared_ptr<const DepthSequence> DepthFuserNode::every_step(const std::shared_ptr<const DepthSequence>& seq,
                                                                std::size_t from) const {
  if (frame_step_ == 1 && from == 0) return seq;
  const std::size_t step = static_cast<std::size_t>(frame_step_);
  auto view = std::make_shared<DepthSequence>(*seq);
  view->frames.clear();
  std::vector<std::size_t> index;
  for (std::size_t i = (from + step - 1) / step * step; i < seq->frames.size(); i += step) {
    view->frames.push_back(seq->frames[i]);
    index.push_back(i);
  }
  // Frames still load lazily from the reader's own source.
  view->load = [seq, index = std::move(index)](std::size_t i, DepthImage& out) { seq->load(index.at(i), out); };
  return view;
}

void DepthFuserNode::align(Context& ctx, Fused& f, std::shared_ptr<const DepthSequence>& seq) {
  FusionOptions& fusion = f.options;
  const auto start = std::chrono::steady_clock::now();
  const JointAlignResult a = joint_align(*seq, fusion, align_options_, ctx.threads());
  // The bias the alignment saw left is taken off as well: the poses were adjusted to the ranges without it.
  if (fusion.range_bias.empty()) fusion.range_bias.assign(a.range_bias.size(), 0.0f);
  for (std::size_t px = 0; px < fusion.range_bias.size() && px < a.range_bias.size(); ++px)
    fusion.range_bias[px] += a.range_bias[px];
  fusion.range_table.add(a.range_table);
  auto adjusted = std::make_shared<DepthSequence>(*seq);
  // How far the alignment moved and turned the aligned frames as a whole (their camera centres' mean move and their
  // mean turn, in the walk's world frame): no overlap sees either, so the prior decides them.
  Eigen::Vector3d common = Eigen::Vector3d::Zero(), turn = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < adjusted->frames.size(); ++i) {
    const Eigen::Isometry3d& device = adjusted->frames[i].camera_to_world;
    common += a.poses[i].translation() - device.translation();
    const Eigen::AngleAxisd d(a.poses[i].linear() * device.linear().transpose());
    turn += d.angle() * d.axis();
    adjusted->frames[i].camera_to_world = a.poses[i];
  }
  if (a.aligned > 0) common /= static_cast<double>(a.aligned), turn /= static_cast<double>(a.aligned);
  ctx.metric("align_common_shift", std::vector<double>{common.x(), common.y(), common.z()});
  const Eigen::Vector3d turn_deg = turn * 180 / M_PI;
  ctx.metric("align_common_turn_deg", std::vector<double>{turn_deg.x(), turn_deg.y(), turn_deg.z()});
  seq = std::move(adjusted);
  // Over the aligned frames: the others' entries are 0.
  const auto mean = [&a](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return a.aligned == 0 ? 0.0 : s / static_cast<double>(a.aligned);
  };
  const auto most = [](const std::vector<double>& v) {
    return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
  };
  ctx.metric("align_mean_translation", mean(a.translation));
  ctx.metric("align_max_translation", most(a.translation));
  ctx.metric("align_mean_angle", mean(a.angle));
  ctx.metric("align_max_angle", most(a.angle));
  ctx.metric("align_translation", a.translation);
  ctx.metric("align_angle", a.angle);
  ctx.metric("align_aligned", static_cast<std::int64_t>(a.aligned));
  ctx.metric("align_links", static_cast<std::int64_t>(a.links));
  ctx.metric("align_unlinked", static_cast<std::int64_t>(a.unlinked));
  ctx.metric("align_terms", static_cast<std::int64_t>(a.terms));
  ctx.metric("align_residual_before", a.residual_before);
  ctx.metric("align_residual_after", a.residual_after);
  ctx.metric("align_residual_self", a.residual_self);
  // What the frames' noise explains of their disagreement is taken out; the rest is their poses' and the ranges'
  // error the alignment could not take off.
  const double excess = beyond_noise(a.residual_after, a.residual_self);
  ctx.metric("align_disagreement", excess);
  // The same with a bias of the range let free too; the share of the disagreement (as a variance) it explains.
  double share = a.range_share;  // -1: not measured
  if (a.residual_linear >= 0) {
    const double excess_table = beyond_noise(a.residual_after_table, a.residual_self);
    ctx.metric("align_residual_after_table", a.residual_after_table);
    ctx.metric("align_disagreement_table", excess_table);
    ctx.metric("align_range_share", share);
    ctx.metric("align_range_table_correlation", a.table_correlation);
    ctx.metric("align_range_table_moves", a.table_moves);
    const bool by_share = share > align_options_.table_share, by_moves = a.table_moves > align_options_.table_moves;
    const bool tangled = (by_share || by_moves) && a.range_table.empty();
    ctx.metric("align_range_table",
               std::string(!a.range_table.empty() ? "taken off" : tangled ? "not taken: the walk cannot tell it from the field" : "not taken"));
    if (tangled)
      ctx.log().warn("mapping.depth_fuser: align joint: a bias of the range alone explains {:.0f}% of the frames' "
                     "disagreement and would move the map by {:.1f} mm, but this walk cannot tell it from the field "
                     "over the image (their correlation {:.2f}, not below {:.2f}: each range is seen at one row), so "
                     "it is not taken off; robot.register doubts the fit by the share where it is above its "
                     "max_range_share, but cannot see the move: the map may stand that far off (give the device's "
                     "range_scale if it is known). A walk that varies its distance from the cell tells them apart",
                     100 * share, 1e3 * a.table_moves, a.table_correlation, align_options_.table_correlation);
    if (!a.range_table.empty()) {
      // What goes on is the map without it: the disagreement measured again with it off (align_disagreement),
      // none of it the range's.
      const auto [lo, hi] = std::minmax_element(a.range_table.bias.begin(), a.range_table.bias.end());
      const double before = beyond_noise(a.residual_before_table, a.residual_self);
      ctx.metric("align_range_table_knots", a.range_table.bias);
      ctx.metric("align_disagreement_before_table", before);
      ctx.log().info("mapping.depth_fuser: align joint: a bias of the range alone explained {:.0f}% of the frames' "
                     "disagreement (range_table_share {:.0f}%) and moved the map by {:.1f} mm (range_table_moves "
                     "{:.1f} mm): taken off by its {}, with the poses and the field solved with it ({:.1f} to {:.1f} "
                     "mm over 1-3.4 m; the frames disagree by {:.1f} mm beyond their noise after it, {:.1f} mm "
                     "before)",
                     100 * share, 100 * align_options_.table_share, 1e3 * a.table_moves,
                     1e3 * align_options_.table_moves, by_share ? "share" : "move", 1e3 * *lo, 1e3 * *hi,
                     1e3 * excess, 1e3 * before);
      share = 0;
    }
  } else {
    ctx.log().warn("mapping.depth_fuser: align joint: the test for a bias of the range (its share and its move) is "
                   "not made on {} aligned frames (at most 200; align_frames bounds them), so no table is taken off "
                   "and robot.register cannot doubt a fit by it",
                   a.aligned);
  }
  ctx.metric("align_range_bias_centre", a.range_bias_centre);
  ctx.metric("align_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  if (a.unlinked > 0)
    ctx.log().warn("mapping.depth_fuser: align joint: {} of {} aligned frames overlap no other frame and keep their "
                   "device pose", a.unlinked, a.aligned);
  f.disagreement = excess;
  f.noise = a.residual_self;
  f.range_share = share;
}

DepthFuserNode::Fused DepthFuserNode::prepare(Context& ctx, std::shared_ptr<const DepthSequence> seq) {
  Fused f;
  f.frames_in = seq->frames.size();
  f.start = std::chrono::steady_clock::now();
  f.options = options_;
  // The floor is fitted on every frame, frame_step or not: a frame left out of the map still sees the floor from
  // its own place. On walks that see it only at the image's bottom (a robot on a wall's face), every third of 30
  // frames was too few for it where all 30 were not (two of the corpus's eight; plugins/robot/README.md).
  if (calibrate_ != Calibrate::Off) {
    f.options.range_bias = calibrate(ctx, seq, f.level);
  } else {
    ctx.metric("range_calibration", std::string("off"));
    const BiasField given = radial_field(given_);
    report_field(ctx, *seq, given);
    if (!given_.zero()) f.options.range_bias = given.per_pixel(*seq);
  }
  ctx.metric("range_offset", given_.offset);
  ctx.metric("range_edge", given_.edge);
  ctx.metric("range_scale", options_.range_scale);
  seq = every_step(seq, 0);
  if (align_ == Align::Joint) align(ctx, f, seq);
  f.seq = std::move(seq);
  return f;
}

void DepthFuserNode::fuse(Context& ctx, Fused& f, VoxelMeans* into, ScanViews* views) {
  const DepthSequence& seq = *f.seq;
  f.result = fuse_depth(seq, f.options, ctx.threads(), [&](double x) { ctx.progress(x); }, into, false, views);
  check_fused(seq, f.options, f.result);
  f.result.scans->disagreement = f.disagreement;
  f.result.scans->noise = f.noise;
  f.result.scans->range_share = f.range_share;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - f.start).count();
  ctx.metric("frames", static_cast<std::int64_t>(seq.frames.size()));
  ctx.metric("frames_in", static_cast<std::int64_t>(f.frames_in));
  ctx.metric("pixels", static_cast<std::int64_t>(f.result.pixels));
  ctx.metric("points", static_cast<std::int64_t>(f.result.cloud->size()));
  ctx.metric("scan_points", static_cast<std::int64_t>(f.result.scans->points()));
  if (f.options.scan_view_cell > 0) ctx.metric("scan_views", static_cast<std::int64_t>(f.result.views));
  ctx.metric("fused_points", static_cast<std::int64_t>(f.result.points));
  ctx.metric("seconds", seconds);
  ctx.metric("points_per_second", seconds > 0 ? f.result.points / seconds : 0.0);
}

void DepthFuserNode::run(Context& ctx) {
  Fused f = prepare(ctx, ctx.input(kDepth));
  fuse(ctx, f);
  publish(ctx, f);
}

void DepthFuserNode::publish(Context& ctx, const Fused& f) {
  const FusionResult& r = f.result;
  if (options_.icp) {
    std::vector<double> t, a;
    std::int64_t unregistered = 0;
    double tsum = 0, asum = 0, tmax = 0, amax = 0;
    for (std::size_t i = 0; i < r.corrections.size(); ++i) {
      const auto& c = r.corrections[i];
      t.push_back(c.translation);
      a.push_back(c.angle);
      // The first frame seeds the map and has nothing to register against.
      if (!c.registered && i > 0) ++unregistered;
      tsum += c.translation;
      asum += c.angle;
      tmax = std::max(tmax, c.translation);
      amax = std::max(amax, c.angle);
    }
    const double n = std::max<std::size_t>(1, r.corrections.size() > 1 ? r.corrections.size() - 1 : 1);
    ctx.metric("icp_mean_translation", tsum / n);
    ctx.metric("icp_max_translation", tmax);
    ctx.metric("icp_mean_angle", asum / n);
    ctx.metric("icp_max_angle", amax);
    ctx.metric("icp_translation", t);
    ctx.metric("icp_angle", a);
    ctx.metric("icp_unregistered", unregistered);
  }
  ctx.output(kCloud, r.cloud);
  ctx.output(kScans, r.scans);
}

}  // namespace cellmap::mapping
