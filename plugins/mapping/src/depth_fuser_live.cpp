// mapping.depth_fuser in a live run (docs/live.md): a frame costs its own fusion, not the map's.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>

#include "depth_fuser_node.hpp"

namespace cellmap::mapping {

namespace {

// A floor estimate on a part of the walk is redone when the walk has grown by this much since: often enough to
// follow it early, rarely enough that the re-fusion it needs stays a small share of the walk's time.
constexpr double kRecalibrateGrowth = 1.5;
constexpr double kRetryGrowth = 1.2;           // after a fit the floor could not tell
constexpr std::size_t kFirstCalibration = 10;  // frames before the floor is first tried
// Frames fused at a time after a refit: a long refit of a fast walk has hundreds of frames to fuse again, whose
// images and points held at once took gigabytes (a 40 Hz replay).
constexpr std::size_t kCatchUpFrames = 16;

}  // namespace

void DepthFuserNode::begin(Context& ctx) {
  live_ = Live{};
  live_.points = std::make_shared<PointCloud>();
  live_.scans = std::make_shared<ScanSet>();
  if (options_.voxel > 0) live_.means = std::make_shared<VoxelMeans>(options_.voxel);
  if (options_.scan_view_cell > 0) live_.views = std::make_shared<ScanViews>(options_.scan_view_cell, options_.scan_view_angle);
  if (calibrate_ != Calibrate::Off) {
    live_.calibration = "pending: not enough frames yet to fit the floor";
  } else {
    live_.calibration = given_.zero() ? "off" : "given (range_offset, range_edge)";
    if (options_.range_scale != 0)
      live_.calibration = given_.zero() ? "given (range_scale)" : "given (range_offset, range_edge, range_scale)";
  }
  if (whole_walk())
    ctx.log().warn("mapping.depth_fuser: {} moves each frame by what the whole walk shows: in a live run it runs on the "
                   "schedule over every frame so far, not per frame", options_.icp ? "icp" : "align joint");
}

FusionResult DepthFuserNode::append(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, std::size_t from) {
  auto fresh = every_step(seq, from);
  if (live_.level.valid && !fresh->frames.empty()) {
    // Levelled as the last fit levelled its own frames, so that a walk's later frames sit on the same floor.
    auto levelled = std::make_shared<DepthSequence>(*fresh);
    const FloorCalibrationOptions fo = floor_options();
    const std::size_t step = static_cast<std::size_t>(frame_step_), first = (from + step - 1) / step * step;
    // Read once: the fusion takes the images the levelling read.
    auto images = std::make_shared<std::vector<DepthImage>>(levelled->frames.size());
    for (std::size_t i = 0; i < levelled->frames.size(); ++i) {
      // By its index in the walk, as the fit takes its floor pixels.
      const std::size_t f = first + i * step;
      seq->load(f, (*images)[i]);
      levelled->frames[i].camera_to_world.translation() -=
          frame_height_error(*seq, f, (*images)[i], live_.level, fo) * live_.level.up;
    }
    levelled->load = [images](std::size_t i, DepthImage& out) { out = images->at(i); };
    live_.levelled += levelled->frames.size();
    fresh = std::move(levelled);
  }
  live_.frames_in = seq->frames.size();
  live_.seq = seq;
  if (fresh->frames.empty()) return {};
  if (live_.frames == 0) {
    live_.points->frame = live_.scans->frame = seq->frame;
    if (calibrate_ == Calibrate::Off && !given_.zero()) live_.bias = radial_field(given_).per_pixel(*seq);
  }
  FusionOptions o = options_;
  o.range_bias = live_.bias;
  o.range_table = live_.range_table;
  FusionResult r = fuse_depth(*fresh, o, ctx.threads(), {}, live_.means.get(), true, live_.views.get());
  auto& points = live_.points->points;
  const std::size_t at = points.size();
  const auto& scanned = r.scans->cloud->points;
  points.insert(points.end(), scanned.begin(), scanned.end());
  for (auto s : r.scans->scans) {
    s.begin += at;
    s.end += at;
    live_.scans->scans.push_back(s);
  }
  live_.frames += fresh->frames.size();
  live_.pixels += r.pixels;
  return r;
}

void DepthFuserNode::catch_up(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, std::size_t from) {
  for (std::size_t at = from; at < seq->frames.size(); at += kCatchUpFrames) {
    const std::size_t to = std::min(seq->frames.size(), at + kCatchUpFrames);
    auto part = seq;
    if (to < seq->frames.size()) {
      // The first `to` frames, loading as seq's do.
      auto first = std::make_shared<DepthSequence>(*seq);
      first->frames.resize(to);
      part = std::move(first);
    }
    append(ctx, part, at);
  }
  live_.seq = seq;
}

void DepthFuserNode::add(Context& ctx) {
  const auto seq = ctx.input(kDepth);
  FusionResult r;
  {
    std::lock_guard<std::mutex> lock(live_mu_);
    if (whole_walk() || seq->frames.size() <= live_.frames_in) return;
    r = append(ctx, seq, live_.frames_in);
  }
  if (!r.cloud) return;
  // The delta, for what follows the walk frame by frame (the page's marking): the new frames' points and scans.
  ctx.emit(kCloud, std::shared_ptr<const PointCloud>(r.cloud));
  ctx.emit(kScans, std::shared_ptr<const ScanSet>(r.scans));
}

void DepthFuserNode::snapshot(Context& ctx, bool last) {
  const auto seq = ctx.input(kDepth);
  const bool calibrating = calibrate_ != Calibrate::Off;
  bool refit = false;
  {
    std::lock_guard<std::mutex> lock(live_mu_);
    // After a fit the floor could not tell, sooner: the walk may show it a few frames on.
    const double growth = live_.calibrated_at > 0 && live_.bias.empty() ? kRetryGrowth : kRecalibrateGrowth;
    const bool due = refitting() && !last && live_.frames >= kFirstCalibration &&
                     (live_.calibrated_at == 0 || static_cast<double>(live_.frames) >= growth * live_.calibrated_at);
    // A long walk ends with its map as fused: the batch fusion would cost every frame again (final_refit_frames).
    const bool batch_end = last && refitting() &&
                           (live_.frames <= static_cast<std::size_t>(final_refit_) || live_.calibrated_at == 0);
    refit = whole_walk() || batch_end || due;
  }
  // The last snapshot of a walk up to final_refit_frames is the batch fusion whenever the live one took a shortcut,
  // so the walk's final map is the one `cellmap run` makes of its recording. A refit runs beside the frames still
  // coming, outside the lock.
  if (refit && refit_snapshot(ctx, seq, last)) return;
  std::shared_ptr<PointCloud> cloud;
  std::shared_ptr<ScanSet> scans;
  std::size_t frames = 0, frames_in = 0, pixels = 0, levelled = 0;
  std::string calibration;
  {
    std::lock_guard<std::mutex> lock(live_mu_);
    if (live_.frames == 0)
      throw Error(fmt::format("{}: no frame fused yet", seq->frames.empty() ? "depth sequence" : seq->frames.front().source));
    // Copies: the frames that come next are added to the live state while this one is read downstream.
    scans = std::make_shared<ScanSet>(*live_.scans);
    if (live_.means) {
      cloud = std::make_shared<PointCloud>();
      cloud->frame = live_.points->frame;
      live_.means->append_means(cloud->points);
      scans->cloud = std::make_shared<PointCloud>(*live_.points);
    } else {
      cloud = std::make_shared<PointCloud>(*live_.points);
      scans->cloud = cloud;
    }
    frames = live_.frames;
    frames_in = live_.frames_in;
    pixels = live_.pixels;
    levelled = live_.levelled;
    calibration = live_.calibration;
  }
  ctx.metric("range_calibration", calibrating ? std::string("live") : std::string("off"));
  ctx.metric("live_calibration", calibration);
  if (last && refitting())
    ctx.metric("final_map", fmt::format("as fused frame by frame: {} frames, more than final_refit_frames {}", frames,
                                        final_refit_));
  ctx.metric("frames", static_cast<std::int64_t>(frames));
  ctx.metric("frames_levelled_live", static_cast<std::int64_t>(levelled));
  ctx.metric("frames_in", static_cast<std::int64_t>(frames_in));
  ctx.metric("pixels", static_cast<std::int64_t>(pixels));
  ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
  ctx.output(kCloud, std::shared_ptr<const PointCloud>(cloud));
  ctx.output(kScans, std::shared_ptr<const ScanSet>(scans));
}

bool DepthFuserNode::refit_snapshot(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, bool last) {
  const bool calibrating = calibrate_ != Calibrate::Off, refits = refitting() && !whole_walk();
  // After the last snapshot no frame comes: its state would be built for nothing.
  const bool carry_on = refits && !last;
  Fused f = prepare(ctx, seq);
  if (refits) {
    std::lock_guard<std::mutex> lock(live_mu_);
    // Skipped again: every frame so far was fused uncalibrated and unlevelled, which is what fusing them again
    // would give (the sums are exact), so the fit cost only its look at the floor. Not so with the alignment: it
    // moved the frames it aligned.
    const bool same = carry_on && align_ == Align::None && f.options.range_bias.empty() && live_.bias.empty();
    live_.bias = f.options.range_bias;
    live_.range_table = f.options.range_table;
    live_.level = f.level;
    live_.calibrated_at = f.seq->frames.size();
    if (align_ == Align::Joint)
      live_.calibration = fmt::format("the joint alignment's field{}, from the first {} frames",
                                      calibrating ? " and the floor's fit (see the log)" : "", live_.calibrated_at);
    else
      live_.calibration =
          f.options.range_bias.empty()
              ? fmt::format("skipped at {} frames (the floor did not tell it; see the log)", f.frames_in)
              : fmt::format("estimated on the floor of the first {} frames", f.frames_in);  // all read, frame_step or not
    if (same) return false;
  }
  auto means = options_.voxel > 0 && carry_on ? std::make_shared<VoxelMeans>(options_.voxel) : nullptr;
  auto views = options_.scan_view_cell > 0 && carry_on
                   ? std::make_shared<ScanViews>(options_.scan_view_cell, options_.scan_view_angle)
                   : nullptr;
  fuse(ctx, f, means.get(), views.get());
  if (refits) {
    std::lock_guard<std::mutex> lock(live_mu_);
    if (carry_on) {
      const auto latest = live_.seq;
      const std::size_t had = live_.frames_in;
      live_.points = std::make_shared<PointCloud>(*f.result.scans->cloud);
      live_.scans = std::make_shared<ScanSet>(*f.result.scans);
      live_.scans->cloud.reset();
      live_.means = std::move(means);
      live_.views = std::move(views);
      live_.frames = f.seq->frames.size();
      live_.levelled = 0;
      live_.frames_in = seq->frames.size();
      live_.pixels = f.result.pixels;
      // The frames that came while the fit ran, fused again with its estimate and levelled by it.
      if (latest && had > live_.frames_in) catch_up(ctx, latest, live_.frames_in);
    }
    ctx.metric("live_calibration", live_.calibration);
  }
  if (last) ctx.metric("final_map", std::string("the batch fusion of every frame"));
  publish(ctx, f);
  return true;
}

}  // namespace cellmap::mapping
