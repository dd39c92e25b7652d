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
          "(point-to-plane, seeded by the device pose) against the map fused so far, frame after frame; the "
          "per-frame corrections are reported. The sensor's range bias (an offset plus a term growing with the squared "
          "ray angle, the paper's Tables I-II) is taken off every range: given once per device (`range_offset`, "
          "`range_edge`), or estimated from the recording's own floor (`calibrate_range: floor`).")
      .input<DepthSequence>("depth", "posed depth frames from a reader")
      .output<PointCloud>("cloud", "all frames' points in the world frame")
      .output<ScanSet>("scans", "one scan per frame with its sensor origin, for free-space ray casting");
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
      .describe("fuse the first frame and every n-th after it (a few frames are enough to find the robot in)");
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
  b.integer("icp_iterations", o.icp_iterations, 20).range(1, 200).describe("Gauss-Newton steps per frame").when(icp);
  b.integer("icp_points", o.icp_points, 3000).range(50, 1000000).with_unit("points")
      .describe("points of each frame used to register it").when(icp);
  const auto floor = [this] { return calibrate_; };
  // A 0 given with the calibration says "no bias" and is let through, so that a graph can pass both on.
  const auto not_both = [this](const char* name) {
    return [this, name] {
      return fmt::format("{} is set and calibrate_range is floor: give the bias or estimate it, not both", name);
    };
  };
  b.real("range_offset", o.range_bias.offset, 0).range(-0.1, 0.1).with_unit("m").mark_set(offset_set_)
      .describe("the sensor's range bias on the optical axis (measured ranges too long by this), taken off every range")
      .check([this] { return !(calibrate_ && offset_set_ && options_.range_bias.offset != 0); }, not_both("range_offset"));
  b.real("range_edge", o.range_bias.edge, 0).range(-0.2, 0.2).with_unit("m").mark_set(edge_set_)
      .describe("extra range bias at the widest ray, growing with (ray angle / widest angle)^2; the angle is taken "
                "from the optical axis, the ray table's z")
      .check([this] { return !(calibrate_ && edge_set_ && options_.range_bias.edge != 0); }, not_both("range_edge"));
  b.choice("calibrate_range", calibrate_, "off", {{"off", false}, {"floor", true}})
      .describe("floor: estimate range_offset and range_edge from this recording's floor (flat, level, seen near and "
                "far); the run fails with what is missing when the floor cannot tell them");
  b.boolean("level_poses", level_poses_, true).when(floor, "is read only with calibrate_range: floor")
      .describe("take each frame's height error, seen as its floor's height against the median, off its pose");
  b.vector("up", up_, {0, 1, 0}, 3)
      .describe("world up, for the floor (HoloLens world coordinates are y-up)")
      .when(floor, "is read only with calibrate_range: floor")
      .check([this] { return up_.norm() > 0.5; }, [this] {
        return fmt::format("up [{}, {}, {}] is not a direction: give the world's up, e.g. [0, 1, 0]", up_.x(), up_.y(),
                           up_.z());
      });
}

void DepthFuserNode::run(Context& ctx) {
  auto seq = ctx.input<DepthSequence>("depth");
  const std::size_t frames_in = seq->frames.size();
  if (frame_step_ > 1) {
    // A view of every n-th frame: frames still load lazily from the reader's own source.
    auto every = std::make_shared<DepthSequence>(*seq);
    every->frames.clear();
    for (std::size_t i = 0; i < frames_in; i += static_cast<std::size_t>(frame_step_))
      every->frames.push_back(seq->frames[i]);
    const std::size_t step = static_cast<std::size_t>(frame_step_);
    every->load = [seq, step](std::size_t i, DepthImage& out) { seq->load(i * step, out); };
    seq = std::move(every);
  }
  const auto t0 = std::chrono::steady_clock::now();
  FusionOptions options = options_;
  if (calibrate_) {
    FloorCalibrationOptions fo;
    fo.up = up_;
    fo.min_range = options.min_range;
    fo.max_range = options.max_range;
    const FloorCalibration c = calibrate_on_floor(*seq, fo, ctx.threads());
    options.range_bias = c.bias;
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
    }
    ctx.metric("range_offset_sigma", c.sigma_offset);
    ctx.metric("range_edge_sigma", c.sigma_edge);
    ctx.metric("floor_pixels", static_cast<std::int64_t>(c.pixels));
    ctx.metric("floor_frames", static_cast<std::int64_t>(c.frames));
    ctx.metric("floor_rms", c.rms);
    ctx.metric("floor_tilt_deg", c.tilt_deg);
    ctx.log().info("mapping.depth_fuser: range bias from the floor: offset {:.2f} ± {:.2f} mm, edge {:.2f} ± {:.2f} mm "
                   "({} pixels in {} frames, residual {:.1f} mm, tilt {:.2f} deg); give range_offset and range_edge "
                   "to use it for this device's other recordings",
                   c.bias.offset * 1000, c.sigma_offset * 1000, c.bias.edge * 1000, c.sigma_edge * 1000, c.pixels,
                   c.frames, c.rms * 1000, c.tilt_deg);
  }
  ctx.metric("range_offset", options.range_bias.offset);
  ctx.metric("range_edge", options.range_bias.edge);
  FusionResult r = fuse_depth(*seq, options, ctx.threads(), [&](double f) { ctx.progress(f); });
  check_fused(*seq, options, r);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ctx.metric("frames", static_cast<std::int64_t>(seq->frames.size()));
  ctx.metric("frames_in", static_cast<std::int64_t>(frames_in));
  ctx.metric("pixels", static_cast<std::int64_t>(r.pixels));
  ctx.metric("points", static_cast<std::int64_t>(r.cloud->size()));
  ctx.metric("seconds", seconds);
  ctx.metric("points_per_second", seconds > 0 ? r.cloud->size() / seconds : 0.0);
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
  ctx.output("cloud", r.cloud);
  ctx.output("scans", r.scans);
}

}  // namespace cellmap::mapping
