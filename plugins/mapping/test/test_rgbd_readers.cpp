#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "cellmap/error.hpp"
#include "depth_folder_reader.hpp"
#include "depth_fusion.hpp"
#include "image_io.hpp"
#include "test_util.hpp"
#include "tum_reader.hpp"

namespace cellmap::mapping {
namespace {

namespace fs = std::filesystem;

fs::path tum_png() { return test::data_dir() / "rgbd/tum-single-frame/TUM_depth.png"; }
fs::path redwood() { return test::data_dir() / "rgbd/redwood-icl-livingroom-5"; }

TEST(TumReader, RealFrameUnprojectsWithTheTumScale) {
  const fs::path dir = test::fresh_dir("tum");
  test::write_text(dir / "depth.txt", "# depth maps\n1305031102.160407 " + tum_png().string() + "\n");
  // A pose 5 ms off the frame, inside the 20 ms tolerance: x shift of 1 m, no rotation.
  test::write_text(dir / "groundtruth.txt",
                   "# timestamp tx ty tz qx qy qz qw\n1305031101.0 9 9 9 0 0 0 1\n"
                   "1305031102.1654 1.0 0.0 0.0 0.0 0.0 0.0 1.0\n");
  TumOptions o;
  o.folder = dir;
  const auto seq = read_tum(o);
  ASSERT_EQ(seq->frames.size(), 1u);
  EXPECT_EQ(seq->frames[0].timestamp, 1305031102160407);
  EXPECT_EQ(seq->width, 640);
  EXPECT_FALSE(seq->range_along_ray);
  DepthImage im;
  seq->load(0, im);
  // Independent check of the PNG decode: the data set documents 1.46-9.33 m at value / 5000.
  std::uint16_t lo = 65535, hi = 0;
  for (auto v : im.depth)
    if (v) { lo = std::min(lo, v); hi = std::max(hi, v); }
  EXPECT_NEAR(lo / 5000.0, 1.46, 0.01);
  EXPECT_NEAR(hi / 5000.0, 9.33, 0.01);

  FusionOptions f;
  f.min_range = 0;
  f.max_range = 100;
  const auto r = fuse_depth(*seq, f, 2);
  std::size_t valid = 0;
  for (auto v : im.depth) valid += v != 0;
  ASSERT_EQ(r.cloud->size(), valid);
  // Pixel by pixel: z = value / 5000, x = (u - cx) z / fx + 1 (the pose), y = (v - cy) z / fy.
  std::size_t k = 0;
  double worst = 0;
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const auto d = im.depth[v * 640 + u];
      if (!d) continue;
      const double z = d / 5000.0;
      const Eigen::Vector3d want((u - 319.5) * z / 525.0 + 1.0, (v - 239.5) * z / 525.0, z);
      worst = std::max(worst, (r.cloud->points[k++].cast<double>() - want).norm());
    }
  EXPECT_LT(worst, 1e-5);
}

TEST(TumReader, DepthFolderListingWithoutDepthTxt) {
  const fs::path dir = test::fresh_dir("tum_folder");
  fs::create_directories(dir / "depth");
  fs::copy_file(tum_png(), dir / "depth" / "1305031102.160407.png");
  fs::copy_file(tum_png(), dir / "depth" / "1305031102.194330.png");
  test::write_text(dir / "groundtruth.txt", "1305031102.1600 0 0 0 0 0 0 1\n1305031102.1950 0 0 1 0 0 0 1\n");
  TumOptions o;
  o.folder = dir;
  const auto seq = read_tum(o);
  ASSERT_EQ(seq->frames.size(), 2u);
  EXPECT_DOUBLE_EQ(seq->frames[1].camera_to_world.translation().z(), 1.0);
}

TEST(DepthFolderReader, RedwoodIntrinsicsJsonAndTrajectory) {
  DepthFolderOptions o;
  o.folder = redwood();
  o.trajectory = redwood() / "trajectory.log";
  o.intrinsics = redwood() / "camera_primesense.json";
  const auto seq = read_depth_folder(o);
  ASSERT_EQ(seq->frames.size(), 5u);
  EXPECT_EQ(seq->width, 640);
  EXPECT_EQ(seq->height, 480);
  // Pixel (319.5, 239.5) is the principal point of camera_primesense.json: its ray is the optical axis.
  EXPECT_NEAR(seq->rays[240 * 640 + 320].x(), 0.5 / 525.0, 1e-7);
  EXPECT_NEAR(seq->frames[2].camera_to_world.translation().z(), 2.1247894438735306, 1e-12);
}

TEST(DepthFolderReader, IntrinsicsSizeThatIsNotAWholeNumberIsAnError) {
  // fuzz_pinhole_json: a width of 1e30 was cast to int (undefined behaviour) before the plausibility check.
  const fs::path dir = test::fresh_dir("intrinsics_float");
  const fs::path f = dir / "camera.json";
  test::write_text(f, R"({"width": 1e30, "height": 480, "intrinsic_matrix": [525,0,0,0,525,0,319.5,239.5,1]})");
  try {
    read_open3d_intrinsics(f);
    FAIL() << "accepted a width of 1e30";
  } catch (const cellmap::Error& e) {
    EXPECT_EQ(std::string(e.what()), f.string() + ": width must be a whole number of pixels, got 1e+30");
  }
}

TEST(DepthFolderReader, SevenScenesLayoutGivesTheSameFrames) {
  const fs::path dir = test::fresh_dir("7scenes");
  DepthFolderOptions red;
  red.folder = redwood();
  red.trajectory = redwood() / "trajectory.log";
  const auto a = read_depth_folder(red);
  for (int i = 0; i < 5; ++i) {
    char stem[32];
    std::snprintf(stem, sizeof(stem), "frame-%06d", i);
    fs::copy_file(redwood() / "depth" / (std::string("0000") + std::to_string(i) + ".png"),
                  dir / (std::string(stem) + ".depth.png"));
    Eigen::Matrix4d m = a->frames[i].camera_to_world.matrix();
    std::string text;  // 7-Scenes writes four rows of four tab-separated values
    for (int r = 0; r < 4; ++r)
      text += fmt::format("{:.17g}\t{:.17g}\t{:.17g}\t{:.17g}\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
    test::write_text(dir / (std::string(stem) + ".pose.txt"), text);
  }
  DepthFolderOptions seven;
  seven.folder = dir;
  const auto b = read_depth_folder(seven);
  ASSERT_EQ(b->frames.size(), 5u);
  FusionOptions f;
  f.min_range = 0.5;
  f.max_range = 4;
  const auto ca = fuse_depth(*a, f, 2).cloud, cb = fuse_depth(*b, f, 2).cloud;
  ASSERT_EQ(ca->size(), cb->size());
  double worst = 0;
  for (std::size_t i = 0; i < ca->size(); ++i) worst = std::max(worst, double((ca->points[i] - cb->points[i]).norm()));
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace cellmap::mapping
