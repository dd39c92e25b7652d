#include "stream_node.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "cellmap/kit/image_io.hpp"
#include "cellmap/kit/stream_recorder.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::hl2ss {

namespace {

// A matrix as the recording's reader gets it back from the text the recording holds (its last 16 values, each
// "%.9g", made rigid as the reader does), so the live frames carry the very poses the folder maps with.
Eigen::Isometry3d as_read_back(const std::string& text, const std::string& what) {
  std::vector<double> v;
  const char* p = text.c_str();
  while (*p) {
    char* end = nullptr;
    const double x = std::strtod(p, &end);
    if (end == p) {
      ++p;
      continue;
    }
    v.push_back(x);
    p = end;
  }
  if (v.size() < 16) throw Error(fmt::format("{}: {} values, expected a 4x4 matrix", what, v.size()));
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) m(k / 4, k % 4) = v[v.size() - 16 + static_cast<std::size_t>(k)];
  return checked_rigid(m, what);
}

}  // namespace

NodeSpec StreamNode::spec() {
  return NodeSpec("hl2ss.stream", "A HoloLens 2's long-throw stream (hl2ss) as a growing depth sequence, recorded as it comes")
      .live_source()
      .output(kDepth, "the frames recorded so far with their camera-to-world poses, as mapping.read_stream_recorder reads the recording")
      .describe(
          "Records the stream exactly as hl2ss.capture does (the same parameters, faults and StreamRecorder folder), "
          "and after each frame is on disk emits the recording so far, so that in `cellmap live` the fuser integrates "
          "each frame as it arrives. Its last value, when the stream ends or the person ends the walk, is the whole recording, the one "
          "`cellmap run` of a raw-depth graph maps from the folder afterwards. In `cellmap run` it records the walk "
          "and then publishes it, which maps the walk after it ends.");
}

void StreamNode::params(ParamBinder& b) { bind_capture_params(b, options_); }

void StreamNode::run(Context& ctx) {
  using Layout = kit::StreamRecorderLayout;
  CaptureOptions o = options_;
  const Layout layout{o.folder, Layout::kLongThrow};
  // The sequence as the recording's reader builds it from the files (the rays read back from the lut written,
  // the pose as rig to world times camera to rig), so the walk's final value maps as its folder does.
  auto seq = std::make_shared<DepthSequence>();
  Eigen::Isometry3d camera_to_rig = Eigen::Isometry3d::Identity();
  o.on_frame = [&](const Frame& f, const kit::Hl2ssCalibration& cal) {
    if (seq->rays.empty()) {
      seq->width = Layout::kWidth;
      seq->height = Layout::kHeight;
      seq->depth_scale = Layout::kDepthScale;
      seq->range_along_ray = true;
      seq->rays = kit::read_stream_recorder_lut(layout.lut(), layout.lut().string(), Layout::kWidth, Layout::kHeight);
      camera_to_rig =
          as_read_back(kit::stream_recorder_matrix(cal.rig_to_camera.matrix()), layout.extrinsics().string()).inverse();
    }
    DepthSequence::Frame frame;
    frame.timestamp = static_cast<std::int64_t>(f.timestamp);
    frame.source = fmt::format("{} (frame {}, timestamp {})",
                               (layout.frames_folder() / Layout::depth_name(frame.timestamp)).string(),
                               seq->frames.size(), frame.timestamp);
    const auto rig = kit::stream_recorder_pose_line(frame.timestamp, rig_to_world(f.pose_stored).matrix());
    frame.camera_to_world = as_read_back(rig, layout.rig2world().string()) * camera_to_rig;
    auto next = std::make_shared<DepthSequence>(*seq);
    next->frames.push_back(std::move(frame));
    // The load names the frames by value: a sequence that held itself through its load would never be freed.
    auto names = std::make_shared<std::vector<std::pair<std::int64_t, std::string>>>();
    names->reserve(next->frames.size());
    for (const auto& fr : next->frames) names->emplace_back(fr.timestamp, fr.source);
    next->load = [folder = layout.frames_folder(), names](std::size_t i, DepthImage& out) {
      const auto& [stamp, what] = names->at(i);
      const kit::ImageSize size{Layout::kWidth, Layout::kHeight, 0};
      kit::load_depth_image(folder / Layout::depth_name(stamp), what, size, out.depth, true);
      kit::load_depth_image(folder / Layout::brightness_name(stamp), what, size, out.brightness, true);
    };
    seq = next;
    ctx.emit(kDepth, std::shared_ptr<const DepthSequence>(seq));
  };
  run_capture(ctx, o, "stream");
  // Asked to stop with frames recorded: the walk is over (cellmap live's end, or Ctrl-C in cellmap run, whose
  // engine then rolls the run back as interrupted); the recording so far is the value.
  ctx.output(kDepth, std::shared_ptr<const DepthSequence>(seq));
}

}  // namespace cellmap::hl2ss
