#include "replay_node.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <thread>

namespace cellmap::hl2ss {

ReplaySource replay_source(std::shared_ptr<const DepthSequence> seq, std::shared_ptr<const TriangleMesh> mesh) {
  if (seq->width != kWidth || seq->height != kHeight)
    throw Error(fmt::format("depth: {}x{} frames, the long-throw stream carries {}x{}", seq->width, seq->height,
                            kWidth, kHeight));
  if (!seq->range_along_ray) throw Error("depth: z-depth frames; the long-throw stream carries ranges along rays");
  if (seq->frames.empty()) throw Error("depth: no frames");
  ReplaySource src;
  src.frames = seq->frames.size();
  for (std::size_t i = 0; i < src.frames; ++i) {
    const std::int64_t t = seq->frames[i].timestamp;
    if (t < 0 || (i && t <= seq->frames[i - 1].timestamp))
      throw Error(fmt::format("{}: timestamp {} does not increase", seq->frames[i].source, t));
    src.timestamps.push_back(static_cast<std::uint64_t>(t));
  }
  src.calibration = calibration_reply(seq->rays, 1000.0, Eigen::Isometry3d::Identity());
  src.mesh = std::move(mesh);
  const double to_mm = seq->depth_scale * 1000.0;
  src.load = [seq, to_mm](std::size_t i, Frame& f) {
    DepthImage img;
    seq->load(i, img);
    f.depth.resize(kPixels);
    for (std::size_t k = 0; k < kPixels; ++k)
      f.depth[k] = static_cast<std::uint16_t>(std::min(65535.0, std::round(img.depth[k] * to_mm)));
    f.brightness = img.brightness.size() == kPixels ? img.brightness : std::vector<std::uint16_t>(kPixels, 0);
    f.sensor_ticks = static_cast<std::uint64_t>(seq->frames[i].timestamp);
    f.pose_stored = stored_pose(seq->frames[i].camera_to_world);
  };
  return src;
}

NodeSpec ReplayNode::spec() {
  return NodeSpec("hl2ss.replay", "Serve a depth recording over hl2ss's protocol on 127.0.0.1, as a HoloLens 2 would")
      .describe(
          "Long throw on `port` (mode 1: frames with rig-to-world poses; mode 2: the calibration derived from the "
          "recording's ray table) and spatial mapping on `mesh_port` (the mesh, when wired, as one surface). "
          "Listens on loopback only. Frames go out at `rate` (or at the recording's own timestamps), each loop "
          "once; a client that reconnects gets the frame it missed. `faults` injects, once each: `drop@N` "
          "(connection closed halfway through frame N), `stall@N` (frame N stops halfway until the client gives "
          "up), `corrupt_png@N`, `invalid_pose@N` (pose[3][3] = 0) and `calibration_size` (a calibration one row "
          "short). Ends when every loop was sent and `linger` passed without a connection.")
      .input(kDepth, "the recording: 320x288 long-throw ranges with camera-to-world poses")
      .input(kMesh, "the spatial-mapping mesh to serve, world frame");
}

void ReplayNode::params(ParamBinder& b) {
  b.integer("port", options_.port, kLongThrowPort).range(0, 65535).describe("long-throw port; 0: any free port");
  b.integer("mesh_port", options_.mesh_port, kSpatialMappingPort).range(0, 65535)
      .describe("spatial-mapping port; 0: any free port");
  b.real("rate", options_.rate, 0).range(0, 1000).with_unit("Hz")
      .describe("frames per second; 0: at the recording's own timestamps");
  b.integer("loops", options_.loops, 1).range(1, 100000).describe("times through the recording");
  b.real("linger", [this](double v) { options_.linger = Seconds(v); }, 2).range(0, 3600).with_unit("s")
      .describe("after the last frame, how long to keep serving without a connection");
  b.real("stall", [this](double v) { options_.stall = Seconds(v); }, 30).range(0, 3600).with_unit("s")
      .describe("a stalled socket's longest wait for the client to give up");
  b.real("timeout", [this](double v) { options_.timeout = Seconds(v); }, 5).range(0.01, 600).with_unit("s").describe("the longest wait for a client's request");
  b.string("faults", [this](const std::string& v) { options_.faults = parse_faults(v); }, "none")
      .describe("none, or comma-separated faults: drop@N, stall@N, corrupt_png@N, invalid_pose@N, calibration_size");
}

void ReplayNode::run(Context& ctx) {
  auto& log = ctx.log();
  options_.log = [&log](const std::string& s) { log.info("{}", s); };
  ReplayServer server(replay_source(ctx.input(kDepth), ctx.input(kMesh)), options_);
  log.info("replay: long throw on 127.0.0.1:{}, spatial mapping on 127.0.0.1:{}", server.port(), server.mesh_port());
  std::atomic<bool> finished{false};
  std::thread watch([&] {
    while (!finished) {
      if (ctx.cancelled()) server.stop();
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  ReplayStats st;
  try {
    st = server.serve();
  } catch (...) {
    finished = true;
    watch.join();
    throw;
  }
  finished = true;
  watch.join();
  ctx.metric("frames_sent", static_cast<std::int64_t>(st.frames_sent));
  ctx.metric("connections", static_cast<std::int64_t>(st.connections));
  ctx.metric("faults_fired", static_cast<std::int64_t>(st.faults_fired));
  ctx.metric("meshes_sent", static_cast<std::int64_t>(st.meshes_sent));
  if (ctx.cancelled()) throw Cancelled();
}

}  // namespace cellmap::hl2ss
