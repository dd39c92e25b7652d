// Every kind of bad input named in the issue ends in one cellmap::Error line naming the file and the frame.
#include <gtest/gtest.h>

#include <fstream>

#include "depth_folder_reader.hpp"
#include "depth_fusion.hpp"
#include "hl2ss_reader.hpp"
#include "image_io.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"
#include "stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"
#include "test_util.hpp"
#include "tum_reader.hpp"

namespace cellmap::mapping {
namespace {

namespace fs = std::filesystem;
using test::error_of;
constexpr int W = 320, H = 288;

fs::path redwood() { return test::data_dir() / "rgbd/redwood-icl-livingroom-5"; }

void expect_one_line(const std::string& msg, const std::vector<std::string>& parts) {
  ASSERT_FALSE(msg.empty()) << "no error";
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const auto& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

// A small StreamRecorder recording with 3 frames; `pose_lines` replaces the rig2world file when not empty.
fs::path recording(const std::string& name, const std::string& pose_lines = {}) {
  const fs::path dir = test::fresh_dir(name);
  std::vector<Eigen::Vector3f> lut(W * H, Eigen::Vector3f(0, 0, 1));
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", lut);
  test::write_text(dir / "Depth Long Throw_extrinsics.txt", test::matrix_text(Eigen::Matrix4d::Identity(), ","));
  fs::create_directories(dir / "Depth Long Throw");
  std::string poses;
  for (int f = 0; f < 3; ++f) {
    write_pgm16(dir / "Depth Long Throw" / (std::to_string(1000 + f) + ".pgm"), W, H,
                std::vector<std::uint16_t>(W * H, 2000));
    poses += std::to_string(1000 + f) + "," + test::matrix_text(Eigen::Matrix4d::Identity(), ",") + "\n";
  }
  test::write_text(dir / "Depth Long Throw_rig2world.txt", pose_lines.empty() ? poses : pose_lines);
  return dir;
}

std::string fuse_error(const fs::path& dir) {
  return error_of([&] {
    StreamRecorderOptions o;
    o.folder = dir;
    fuse_depth(*read_stream_recorder(o), FusionOptions{}, 2);
  });
}

TEST(BadInput, TruncatedPgm) {
  const fs::path dir = recording("bad_trunc_pgm");
  const fs::path f = dir / "Depth Long Throw" / "1001.pgm";
  test::truncate_copy(f, dir / "cut", 5000);
  fs::rename(dir / "cut", f);
  expect_one_line(fuse_error(dir), {"1001.pgm", "frame 1", "timestamp 1001", "truncated"});
}

TEST(BadInput, CorruptPgmHeader) {
  const fs::path dir = recording("bad_pgm_magic");
  test::write_text(dir / "Depth Long Throw" / "1002.pgm", "P2\n320 288\n65535\n1 2 3");
  expect_one_line(fuse_error(dir), {"1002.pgm", "frame 2", "not a binary PGM"});
  test::write_text(dir / "Depth Long Throw" / "1002.pgm", "P5\n320 288\n");
  expect_one_line(fuse_error(dir), {"1002.pgm", "frame 2", "maxval missing"});
}

TEST(BadInput, PgmOfTheWrongSize) {
  const fs::path dir = recording("bad_pgm_size");
  write_pgm16(dir / "Depth Long Throw" / "1000.pgm", 160, 144, std::vector<std::uint16_t>(160 * 144, 1));
  expect_one_line(fuse_error(dir), {"1000.pgm", "frame 0", "160x144, expected 320x288"});
}

TEST(BadInput, TruncatedTar) {
  const fs::path dir = recording("bad_tar");
  std::vector<std::pair<std::string, std::vector<unsigned char>>> m;
  for (int f = 0; f < 3; ++f)
    m.push_back({std::to_string(1000 + f) + ".pgm", encode_pgm16(W, H, std::vector<std::uint16_t>(W * H, 9))});
  kit::write_tar(dir / "whole.tar", m);
  test::truncate_copy(dir / "whole.tar", dir / "Depth Long Throw.tar", 2 * 512 + 2 * W * H * 2 + 100);
  expect_one_line(fuse_error(dir), {"Depth Long Throw.tar", "member 1", "1001.pgm", "truncated"});
  test::write_text(dir / "Depth Long Throw.tar", std::string(1024, 'x'));
  expect_one_line(fuse_error(dir), {"Depth Long Throw.tar", "member 0", "checksum"});
}

TEST(BadInput, LutOfTheWrongSize) {
  const fs::path dir = recording("bad_lut");
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", std::vector<Eigen::Vector3f>(W * H - 1, Eigen::Vector3f(0, 0, 1)));
  expect_one_line(fuse_error(dir), {"Depth Long Throw_lut.bin", "1105908 bytes, expected 1105920"});
  const auto msg = error_of([] {
    read_hl2ss_calibration(test::data_dir() / "hololens2/longthrow-calibration/calibration/rm_depth_longthrow", 320,
                           240);
  });
  expect_one_line(msg, {"uv2xy.bin", "737280 bytes, expected 614400"});
}

TEST(BadInput, PoseFileWithAMissingMatrix) {
  const std::string id = test::matrix_text(Eigen::Matrix4d::Identity(), ",");
  const fs::path dir = recording("bad_pose_missing", "1000," + id + "\n1001,1,0,0,0,0,1,0\n1002," + id + "\n");
  expect_one_line(fuse_error(dir), {"Depth Long Throw_rig2world.txt: line 2", "expected 17 values", "got 8"});
}

TEST(BadInput, PoseFileWithANonRigidMatrix) {
  const std::string id = test::matrix_text(Eigen::Matrix4d::Identity(), ",");
  Eigen::Matrix4d scaled = Eigen::Matrix4d::Identity();
  scaled(0, 0) = 1.1;
  const fs::path dir = recording("bad_pose_rigid", "1000," + id + "\n1001," + id + "\n1002," +
                                                       test::matrix_text(scaled, ",") + "\n");
  expect_one_line(fuse_error(dir), {"Depth Long Throw_rig2world.txt: line 3", "timestamp 1002", "not a rigid"});
  // Redwood log: a matrix row missing, and a reflection.
  const fs::path d2 = test::fresh_dir("bad_log");
  test::write_text(d2 / "t.log",
                   "0 0 1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n1 1 2\n1 0 0 0\n0 1 0 0\n0 0 0 1\n");
  expect_one_line(error_of([&] { read_redwood_log(d2 / "t.log", "t.log"); }),
                  {"t.log: line 6", "frame 1", "3 of 4 matrix rows"});
  test::write_text(d2 / "t.log", "0 0 1\n1 0 0 0\n0 -1 0 0\n0 0 1 0\n0 0 0 1\n");
  expect_one_line(error_of([&] { read_redwood_log(d2 / "t.log", "t.log"); }),
                  {"t.log: line 1", "frame 0", "not a rigid", "det -1"});
}

TEST(BadInput, TimestampWithNoPose) {
  const std::string id = test::matrix_text(Eigen::Matrix4d::Identity(), ",");
  const fs::path dir = recording("bad_no_pose", "1000," + id + "\n1002," + id + "\n");
  expect_one_line(fuse_error(dir), {"rig2world.txt: no pose for", "1001.pgm", "frame 1", "nearest pose is 1 ticks"});
  // Within a tolerance the nearest pose is taken.
  StreamRecorderOptions o;
  o.folder = dir;
  o.pose_tolerance = 1;
  EXPECT_EQ(read_stream_recorder(o)->frames.size(), 3u);
  // TUM: a frame farther than the tolerance from every groundtruth pose.
  const fs::path t = test::fresh_dir("bad_tum_pose");
  test::write_text(t / "depth.txt", "100.0 " + (test::data_dir() / "rgbd/tum-single-frame/TUM_depth.png").string() + "\n");
  test::write_text(t / "groundtruth.txt", "100.5 0 0 0 0 0 0 1\n");
  TumOptions tum;
  tum.folder = t;
  expect_one_line(error_of([&] { read_tum(tum); }), {"groundtruth.txt: no pose for", "TUM_depth.png", "frame 0",
                                                     "depth.txt: line 1", "0.5000 s away"});
}

fs::path redwood_copy(const std::string& name) {
  const fs::path dir = test::fresh_dir(name);
  fs::create_directories(dir / "depth");
  for (int i = 0; i < 5; ++i) {
    const std::string n = "0000" + std::to_string(i) + ".png";
    fs::copy_file(redwood() / "depth" / n, dir / "depth" / n);
  }
  return dir;
}

std::string redwood_error(const fs::path& dir) {
  return error_of([&] {
    DepthFolderOptions o;
    o.folder = dir;
    o.trajectory = redwood() / "trajectory.log";
    fuse_depth(*read_depth_folder(o), FusionOptions{}, 2);
  });
}

TEST(BadInput, TruncatedAndCorruptPng) {
  const fs::path dir = redwood_copy("bad_png");
  test::truncate_copy(redwood() / "depth/00002.png", dir / "depth/00002.png", 40000);
  expect_one_line(redwood_error(dir), {"00002.png", "frame 2", "corrupt PNG", "truncated"});
  std::string junk(2000, '\x55');
  std::ifstream head(redwood() / "depth/00003.png", std::ios::binary);
  head.read(junk.data(), 60);  // signature and header intact, data garbage
  test::write_text(dir / "depth/00002.png", "");
  fs::copy_file(redwood() / "depth/00002.png", dir / "depth/00002.png", fs::copy_options::overwrite_existing);
  test::write_text(dir / "depth/00003.png", junk);
  expect_one_line(redwood_error(dir), {"00003.png", "frame 3", "corrupt PNG"});
  test::write_text(dir / "depth/00003.png", "not a png at all");
  expect_one_line(redwood_error(dir), {"00003.png", "frame 3", "not a PNG"});
}

TEST(BadInput, SevenScenesFrameWithoutItsPoseFile) {
  const fs::path dir = test::fresh_dir("bad_7scenes");
  fs::copy_file(redwood() / "depth/00000.png", dir / "frame-000000.depth.png");
  fs::copy_file(redwood() / "depth/00001.png", dir / "frame-000001.depth.png");
  test::write_text(dir / "frame-000000.pose.txt", test::matrix_text(Eigen::Matrix4d::Identity(), " "));
  DepthFolderOptions o;
  o.folder = dir;
  expect_one_line(error_of([&] { read_depth_folder(o); }),
                  {"frame-000001.depth.png", "frame 1", "frame-000001.pose.txt is missing"});
}

TEST(BadInput, BrightnessThresholdWithoutBrightness) {
  const fs::path dir = recording("bad_no_ab");
  StreamRecorderOptions o;
  o.folder = dir;
  FusionOptions f;
  f.min_brightness = 10;
  expect_one_line(error_of([&] { fuse_depth(*read_stream_recorder(o), f, 2); }),
                  {"1000.pgm", "frame 0", "no active-brightness image"});
}


// An 8-bit PGM among 16-bit long-throw frames is some other picture: refused in a folder and in a tar.
TEST(BadInput, EightBitPgmInALongThrowRecording) {
  const fs::path dir = recording("bad_8bit");
  std::string eight = "P5\n320 288\n255\n" + std::string(W * H, '\x40');
  test::write_text(dir / "Depth Long Throw" / "1001.pgm", eight);
  expect_one_line(fuse_error(dir), {"1001.pgm (frame 1, timestamp 1001)", "an 8-bit image (maxval 255), not a 16-bit depth frame"});
  std::vector<std::pair<std::string, std::vector<unsigned char>>> m;
  m.push_back({"1000.pgm", encode_pgm16(W, H, std::vector<std::uint16_t>(W * H, 9))});
  m.push_back({"1001.pgm", std::vector<unsigned char>(eight.begin(), eight.end())});
  m.push_back({"1002.pgm", encode_pgm16(W, H, std::vector<std::uint16_t>(W * H, 9))});
  fs::remove_all(dir / "Depth Long Throw");
  kit::write_tar(dir / "Depth Long Throw.tar", m);
  expect_one_line(fuse_error(dir), {"Depth Long Throw.tar:1001.pgm (frame 1, timestamp 1001)", "maxval 255"});
}

// A ray table entry that is NaN or not of unit length is a corrupt calibration; the zero ray is "no ray".
TEST(BadInput, LutRayNotFiniteOrNotUnit) {
  const fs::path dir = recording("bad_lut_ray");
  std::vector<Eigen::Vector3f> lut(W * H, Eigen::Vector3f(0, 0, 1));
  lut[5 * W + 7] = Eigen::Vector3f(std::nanf(""), 0, 1);
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", lut);
  expect_one_line(fuse_error(dir), {"Depth Long Throw_lut.bin: pixel (7, 5): ray (nan, 0, 1) is not finite"});
  lut[5 * W + 7] = Eigen::Vector3f(0, 0.6f, 0.6f);
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", lut);
  expect_one_line(fuse_error(dir), {"pixel (7, 5): ray (0, 0.6, 0.6) is not a unit vector (length 0.848528)"});
  lut[5 * W + 7] = Eigen::Vector3f::Zero();
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", lut);
  StreamRecorderOptions o;
  o.folder = dir;
  const auto seq = read_stream_recorder(o);
  EXPECT_EQ(seq->rays[5 * W + 7], Eigen::Vector3f::Zero());
  EXPECT_EQ(seq->rays[0], Eigen::Vector3f(0, 0, 1));
}

}  // namespace
}  // namespace cellmap::mapping
