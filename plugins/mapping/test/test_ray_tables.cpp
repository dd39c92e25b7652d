// The real HoloLens 2 long-throw ray table unprojects a synthetic depth image to the expected points, read
// through both recording layouts: hl2ss (calibration folder + PNG/PGM frames) and StreamRecorder (files the
// test writes from the same table: lut.bin, extrinsics.txt, rig2world.txt, PGMs, and a tar of them).
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "depth_fusion.hpp"
#include "hl2ss_reader.hpp"
#include "image_io.hpp"
#include "ray_tables.hpp"
#include "stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

namespace fs = std::filesystem;
constexpr int W = 320, H = 288;

fs::path calib() { return test::data_dir() / "hololens2/longthrow-calibration/calibration/rm_depth_longthrow"; }

std::vector<float> raw_floats(const fs::path& f) {
  std::ifstream in(f, std::ios::binary | std::ios::ate);
  std::vector<float> v(static_cast<std::size_t>(in.tellg()) / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(v.size() * 4));
  return v;
}

// Expected world points, computed here in double straight from the hl2ss files.
struct Truth {
  std::vector<float> uv2xy;
  Eigen::Matrix4d rig_to_cam;
  Truth() {
    uv2xy = raw_floats(calib() / "uv2xy.bin");
    const auto e = raw_floats(calib() / "extrinsics.bin");
    Eigen::Matrix4d stored;
    for (int k = 0; k < 16; ++k) stored(k / 4, k % 4) = e[k];
    rig_to_cam = stored.transpose();  // row-vector convention on disk
  }
  Eigen::Vector3d point(std::size_t i, std::uint16_t d, const Eigen::Matrix4d& rig_to_world) const {
    const Eigen::Vector3d xy1(uv2xy[2 * i], uv2xy[2 * i + 1], 1.0);
    const Eigen::Vector3d cam = (d / 1000.0) * xy1 / xy1.norm();
    return (rig_to_world * rig_to_cam.inverse() * cam.homogeneous()).head<3>();
  }
};

std::vector<std::uint16_t> synthetic_depth(int frame) {
  std::vector<std::uint16_t> d(W * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u)
      d[v * W + u] = ((u + 3 * v + frame) % 17 == 0) ? 0 : static_cast<std::uint16_t>(300 + (u * 7 + v * 13 + 101 * frame) % 4500);
  return d;
}

Eigen::Matrix4d rig_pose(int frame) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.linear() = (Eigen::AngleAxisd(0.3 + 0.2 * frame, Eigen::Vector3d(0.2, 1, 0.1).normalized())).toRotationMatrix();
  p.translation() = Eigen::Vector3d(1.5 - frame, 0.2 * frame, -2.0);
  return p.matrix();
}

const std::int64_t kStamps[2] = {132514152351563000, 132514152353563000};

void expect_points(const DepthSequence& seq) {
  const Truth truth;
  ASSERT_EQ(seq.frames.size(), 2u);
  FusionOptions o;
  o.min_range = 0.0;
  o.max_range = 100.0;
  const FusionResult r = fuse_depth(seq, o, 2);
  ASSERT_EQ(r.scans->scans.size(), 2u);
  for (int f = 0; f < 2; ++f) {
    const auto d = synthetic_depth(f);
    std::vector<Eigen::Vector3d> want;
    for (std::size_t i = 0; i < d.size(); ++i)
      if (d[i]) want.push_back(truth.point(i, d[i], rig_pose(f)));
    const PointSpan got = r.scans->points_of(f);
    ASSERT_EQ(got.size(), want.size()) << "frame " << f;
    double worst = 0;
    for (std::size_t k = 0; k < want.size(); ++k) worst = std::max(worst, (got[k].cast<double>() - want[k]).norm());
    EXPECT_LT(worst, 1e-5) << "frame " << f;
    const Eigen::Vector3d origin = (rig_pose(f) * truth.rig_to_cam.inverse()).topRightCorner<3, 1>();
    EXPECT_LT((r.scans->scans[f].origin - origin).norm(), 1e-7);  // the reader re-orthonormalises
  }
}

TEST(RealRayTable, Hl2ssLayoutPngAndPgm) {
  for (const std::string ext : {".png", ".pgm"}) {
    const fs::path dir = test::fresh_dir("hl2ss" + ext);
    fs::create_directories(dir / "frames");
    std::string poses = "# timestamp, rig-to-world row by row\n";
    for (int f = 0; f < 2; ++f) {
      const fs::path file = dir / "frames" / (std::to_string(kStamps[f]) + ext);
      if (ext == ".png") write_png16(file, W, H, synthetic_depth(f));
      else write_pgm16(file, W, H, synthetic_depth(f));
      poses += std::to_string(kStamps[f]) + " " + test::matrix_text(rig_pose(f), " ") + "\n";
    }
    test::write_text(dir / "poses.txt", poses);
    Hl2ssOptions o;
    o.calibration = calib();
    o.frames = dir / "frames";
    o.poses = dir / "poses.txt";
    const auto seq = read_hl2ss(o);
    EXPECT_NEAR(seq->depth_scale, 0.001, 1e-12);
    expect_points(*seq);
  }
}

// The StreamRecorder files, written from the hl2ss table as the HoloLens app would store them.
void write_stream_recorder(const fs::path& dir, bool as_tar) {
  const Truth truth;
  std::vector<Eigen::Vector3f> lut(W * H);
  for (std::size_t i = 0; i < lut.size(); ++i)
    lut[i] = Eigen::Vector3d(truth.uv2xy[2 * i], truth.uv2xy[2 * i + 1], 1.0).normalized().cast<float>();
  kit::write_stream_recorder_lut(dir / "Depth Long Throw_lut.bin", lut);
  test::write_text(dir / "Depth Long Throw_extrinsics.txt", test::matrix_text(truth.rig_to_cam, ",") + "\n");
  std::string poses;
  std::vector<std::pair<std::string, std::vector<unsigned char>>> members;
  for (int f = 0; f < 2; ++f) {
    poses += std::to_string(kStamps[f]) + "," + test::matrix_text(rig_pose(f), ",") + "\n";
    std::vector<std::uint16_t> ab(W * H, 700);
    members.push_back({std::to_string(kStamps[f]) + ".pgm", encode_pgm16(W, H, synthetic_depth(f))});
    members.push_back({std::to_string(kStamps[f]) + "_ab.pgm", encode_pgm16(W, H, ab)});
  }
  test::write_text(dir / "Depth Long Throw_rig2world.txt", poses);
  if (as_tar) {
    kit::write_tar(dir / "Depth Long Throw.tar", members);
  } else {
    fs::create_directories(dir / "Depth Long Throw");
    for (const auto& [name, bytes] : members) {
      std::ofstream out(dir / "Depth Long Throw" / name, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    }
  }
}

TEST(RealRayTable, StreamRecorderTarAndFolder) {
  for (bool tar : {true, false}) {
    const fs::path dir = test::fresh_dir(tar ? "sr_tar" : "sr_folder");
    write_stream_recorder(dir, tar);
    StreamRecorderOptions o;
    o.folder = dir;
    const auto seq = read_stream_recorder(o);
    expect_points(*seq);
    DepthImage im;
    seq->load(1, im);
    ASSERT_EQ(im.brightness.size(), static_cast<std::size_t>(W * H));
    EXPECT_EQ(im.brightness[5], 700);
    // The brightness threshold sees those 700s: above it nothing survives, at it everything does.
    FusionOptions f;
    f.min_range = 0;
    f.max_range = 100;
    f.min_brightness = 701;
    EXPECT_EQ(fuse_depth(*seq, f, 2).cloud->size(), 0u);
    f.min_brightness = 700;
    EXPECT_GT(fuse_depth(*seq, f, 2).cloud->size(), 100000u);
  }
}

TEST(RealRayTable, StreamRecorderTarWrittenByGnuTar) {
  const fs::path dir = test::fresh_dir("sr_gnu_tar");
  write_stream_recorder(dir, false);
  const std::string cmd = "tar -C '" + (dir / "Depth Long Throw").string() + "' -cf '" +
                          (dir / "Depth Long Throw.tar").string() + "' .";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  fs::remove_all(dir / "Depth Long Throw");
  StreamRecorderOptions o;
  o.folder = dir;
  expect_points(*read_stream_recorder(o));
}

TEST(RealRayTable, TarIndexSeesUstarMembers) {
  const fs::path dir = test::fresh_dir("tar_index");
  kit::write_tar(dir / "a.tar", {{"1.pgm", std::vector<unsigned char>(1000, 7)}, {"2.pgm", {1, 2, 3}}});
  const auto m = kit::index_tar(dir / "a.tar");
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].name, "1.pgm");
  EXPECT_EQ(m[0].size, 1000u);
  EXPECT_EQ(m[1].offset, 512u + 1024u + 512u);
  EXPECT_EQ(kit::read_tar_member(dir / "a.tar", m[1]), (std::vector<unsigned char>{1, 2, 3}));
}

}  // namespace
}  // namespace cellmap::mapping
