// The real client against the replay server on 127.0.0.1, with each fault. Every wait is bounded: the server
// lingers 0.3 s, reads time out after at most 2 s, and a test's server is stopped when the test ends.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <thread>

#include "capture.hpp"
#include "cellmap/kit/image_io.hpp"
#include "client.hpp"
#include "replay_server.hpp"
#include "test_util.hpp"

namespace cellmap::hl2ss::test {
namespace {
namespace fs = std::filesystem;

constexpr std::size_t kFrames = 10;

ReplaySource synthetic() {
  static const auto cal = kit::read_hl2ss_calibration(device_calibration(), kWidth, kHeight);
  ReplaySource src;
  src.frames = kFrames;
  for (std::size_t i = 0; i < kFrames; ++i) src.timestamps.push_back(test_frame(i).timestamp);
  src.load = [](std::size_t i, Frame& f) { f = test_frame(i); };
  src.calibration = calibration_reply(cal.rays, 1000.0, cal.rig_to_camera);
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{-1.0f, 0.0f, -1.0f}, {1.5f, 0.0f, -1.0f}, {0.0f, 2.0f, 1.0f}, {0.2f, 0.1f, 2.0f}};
  mesh->triangles = {{0, 1, 2}, {1, 3, 2}};
  src.mesh = mesh;
  return src;
}

// A replay server on free ports, served on its own thread for the test's life.
class Running {
 public:
  explicit Running(const std::string& faults = "", double stall = 5)
      : server_(synthetic(), options(faults, stall)), thread_([this] { stats_ = server_.serve(); }) {}
  ~Running() { finish(); }
  ReplayStats finish() {
    server_.stop();
    if (thread_.joinable()) thread_.join();
    return stats_;
  }
  Endpoint frames(double timeout = 2) const { return {"127.0.0.1", server_.port(), Seconds(timeout)}; }
  Endpoint meshes() const { return {"127.0.0.1", server_.mesh_port(), Seconds(2)}; }

 private:
  static ReplayOptions options(const std::string& faults, double stall) {
    ReplayOptions o;
    o.port = 0, o.mesh_port = 0;
    o.rate = 100;
    o.linger = Seconds(0.3);
    o.stall = Seconds(stall);
    o.timeout = Seconds(2);
    o.faults = parse_faults(faults);
    return o;
  }
  ReplayServer server_;
  ReplayStats stats_;
  std::thread thread_;
};

CaptureOptions capture_options(const Endpoint& at, const fs::path& folder) {
  CaptureOptions o;
  o.at = at;
  o.folder = folder;
  o.reconnect_for = Seconds(0.8);
  o.backoff = Seconds(0.05);
  return o;
}

std::vector<std::string> lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Loopback, ClientReadsEveryFrameWithItsPoseThenTheEnd) {
  Running server;
  LongThrowClient client(server.frames(), 1, kPngFilterPaeth);
  Frame f;
  for (std::size_t i = 0; i < kFrames; ++i) {
    client.next(f);
    const Frame want = test_frame(i);
    EXPECT_EQ(f.timestamp, want.timestamp);
    EXPECT_EQ(f.sensor_ticks, want.sensor_ticks);
    EXPECT_EQ(f.depth, want.depth);
    EXPECT_EQ(f.brightness, want.brightness);
    EXPECT_EQ(f.pose_stored, want.pose_stored);
  }
  try {
    client.next(f);
    ADD_FAILURE() << "a frame after the last";
  } catch (const NetError& e) {
    EXPECT_EQ(e.kind, NetError::closed);
  }
  EXPECT_EQ(server.finish().frames_sent, kFrames);
}

TEST(Loopback, CalibrationIsTheRecordingsRayTable) {
  Running server;
  const auto cal = fetch_calibration(server.frames());
  const auto want = calibration_from_reply(synthetic().calibration, "want");
  ASSERT_EQ(cal.rays.size(), want.rays.size());
  for (std::size_t i = 0; i < cal.rays.size(); ++i) ASSERT_EQ(cal.rays[i], want.rays[i]) << i;
  EXPECT_TRUE(cal.rig_to_camera.isApprox(want.rig_to_camera));
}

TEST(Loopback, CalibrationOfTheWrongSizeIsRefusedBeforeAnyFrame) {
  Running server("calibration_size");
  const auto at = server.frames();
  const auto folder = fresh_dir("calibration-size");
  EXPECT_EQ(error_of([&] { capture(capture_options(at, folder)); }),
            "calibration from " + at.name() +
                ": 1473364 bytes, expected 1474644 (uv2x, uv2y 288x320, extrinsics 4x4, scale, mapx, mapy, fx fy "
                "cx cy: float32)");
  EXPECT_FALSE(fs::exists(folder));
  EXPECT_EQ(server.finish().frames_sent, 0u);
}

TEST(Loopback, CaptureRecordsEveryFrameInTheStreamRecorderLayout) {
  Running server;
  const auto folder = fresh_dir("capture");
  const CaptureStats st = capture(capture_options(server.frames(), folder));
  EXPECT_EQ(st.frames, kFrames);
  EXPECT_EQ(st.corrupt + st.invalid_pose + st.duplicate, 0u);
  EXPECT_EQ(lines(folder / "Depth Long Throw_rig2world.txt").size(), kFrames);
  EXPECT_EQ(fs::file_size(folder / "Depth Long Throw_lut.bin"), kPixels * 12);
  const Frame want = test_frame(4);
  std::vector<std::uint16_t> depth, ab;
  const auto dir = folder / "Depth Long Throw";
  const auto d = kit::read_file_bytes(dir / (std::to_string(want.timestamp) + ".pgm"), "depth");
  kit::decode_pgm(d.data(), d.size(), "depth", depth);
  const auto a = kit::read_file_bytes(dir / (std::to_string(want.timestamp) + "_ab.pgm"), "ab");
  kit::decode_pgm(a.data(), a.size(), "ab", ab);
  EXPECT_EQ(depth, want.depth);
  EXPECT_EQ(ab, want.brightness);
  // The stream's end reads as a lost connection; the capture then waits reconnect_for and ends.
  EXPECT_EQ(st.reconnects, 1u);
  EXPECT_EQ(error_of([&] { capture(capture_options(server.frames(), folder)); }),
            folder.string() + ": exists and is not empty (a capture never writes over a recording)");
}

TEST(Loopback, CaptureRidesOutEveryFrameFault) {
  // Frame 2's connection is dropped mid-packet and frame 4's stalls mid-packet (the client gives up after its
  // 0.3 s timeout): both frames come again, whole, on the next connection. Frame 5's PNG is corrupt and frame 7
  // has no pose: skipped and counted.
  Running server("drop@2,stall@4,corrupt_png@5,invalid_pose@7");
  const auto folder = fresh_dir("faults");
  std::vector<std::string> log;
  auto o = capture_options(server.frames(0.3), folder);
  o.log = [&log](const std::string& s) { log.push_back(s); };
  const CaptureStats st = capture(o);
  EXPECT_EQ(st.frames, kFrames - 2);
  EXPECT_EQ(st.corrupt, 1u);
  EXPECT_EQ(st.invalid_pose, 1u);
  EXPECT_EQ(st.reconnects, 3u);  // the drop, the stall and the stream's end: one line each
  std::size_t lost = 0;
  for (const auto& l : log) lost += l.find("connection lost") != std::string::npos;
  EXPECT_EQ(lost, 3u);
  const auto poses = lines(folder / "Depth Long Throw_rig2world.txt");
  ASSERT_EQ(poses.size(), kFrames - 2);
  for (std::size_t skipped : {5u, 7u})
    for (const auto& p : poses) EXPECT_NE(p.rfind(std::to_string(test_frame(skipped).timestamp) + ",", 0), 0u);
  EXPECT_EQ(server.finish().faults_fired, 4u);
}

TEST(Loopback, NothingRecordedIsLostWhenTheCaptureStops) {
  Running server;
  const auto folder = fresh_dir("cancel");
  auto o = capture_options(server.frames(), folder);
  // A Ctrl-C two frames in. Counting polls instead (the capture looks every 10 ms) stopped it before its first frame
  // on a loaded machine, which is the other test's case (no frame: nothing written).
  const fs::path poses = folder / "Depth Long Throw_rig2world.txt";
  o.cancelled = [&poses] { return lines(poses).size() >= 2; };
  const CaptureStats st = capture(o);
  EXPECT_TRUE(st.cancelled);
  EXPECT_GE(st.frames, 1u);
  EXPECT_LT(st.frames, kFrames);
  EXPECT_EQ(lines(folder / "Depth Long Throw_rig2world.txt").size(), st.frames);
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(folder / "Depth Long Throw")) files += e.path().extension() == ".pgm";
  EXPECT_EQ(files, 2 * st.frames);
}

TEST(Loopback, ACaptureWithoutAFrameLeavesNothing) {
  std::string every;
  for (std::size_t i = 0; i < kFrames; ++i) every += (i ? "," : "") + fmt::format("invalid_pose@{}", i);
  Running server(every);
  const auto at = server.frames();
  const auto folder = fresh_dir("no-frame");
  EXPECT_EQ(error_of([&] { capture(capture_options(at, folder)); }),
            at.name() + ": no frame recorded (0 corrupt, 10 with an invalid pose; no frame for 0.8 s: the stream "
                        "ended): nothing written");
  EXPECT_FALSE(fs::exists(folder));
}

TEST(Loopback, NoServerEndsTheCaptureWithOneLine) {
  int port = 0;
  {
    Listener gone(0);  // a port nobody listens on once this closes
    port = gone.port();
  }
  auto o = capture_options({"127.0.0.1", port, Seconds(0.5)}, fresh_dir("no-server"));
  o.reconnect_for = Seconds(0.2);
  const std::string e = error_of([&] { capture(o); });
  EXPECT_EQ(e.rfind("127.0.0.1:" + std::to_string(port) + ": no hl2ss long-throw server answered for 0.2 s (", 0), 0u)
      << e;
}

TEST(Loopback, SpatialMappingServesTheMeshAsOneSurface) {
  Running server;
  const auto mesh = fetch_surfaces(server.meshes(), Volume{}, 1000);
  const auto want = synthetic().mesh;
  ASSERT_EQ(mesh->vertices.size(), want->vertices.size());
  EXPECT_EQ(mesh->triangles, want->triangles);
  EXPECT_EQ(mesh->group_names.size(), 1u);
  for (std::size_t i = 0; i < want->vertices.size(); ++i)  // SNORM16 over a 1.5 m half-extent: 46 um steps
    EXPECT_LT((mesh->vertices[i] - want->vertices[i]).cwiseAbs().maxCoeff(), 1e-4f) << i;
}

}  // namespace
}  // namespace cellmap::hl2ss::test
