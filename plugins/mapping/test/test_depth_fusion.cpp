#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>

#include "cellmap/error.hpp"
#include "depth_folder_reader.hpp"
#include "depth_fusion.hpp"
#include "pose_files.hpp"
#include "scan_views.hpp"
#include "voxel_means.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

namespace fs = std::filesystem;

fs::path redwood() { return test::data_dir() / "rgbd/redwood-icl-livingroom-5"; }

std::shared_ptr<DepthSequence> redwood_sequence(const fs::path& trajectory) {
  DepthFolderOptions o;
  o.folder = redwood();
  o.trajectory = trajectory;
  o.intrinsics = redwood() / "camera_primesense.json";
  return read_depth_folder(o);
}

// Median distance from each point of `a` to its nearest neighbour in `b` (PCL's k-d tree is the judge).
double median_nn(PointSpan a, PointSpan b) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pb(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : b) pb->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(pb);
  std::vector<double> d;
  std::vector<int> idx(1);
  std::vector<float> sq(1);
  for (std::size_t i = 0; i < a.size(); i += 7) {
    tree.nearestKSearch(pcl::PointXYZ(a[i].x(), a[i].y(), a[i].z()), 1, idx, sq);
    d.push_back(std::sqrt(sq[0]));
  }
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

FusionOptions wide() {
  FusionOptions f;
  f.min_range = 0.3;
  f.max_range = 5.0;
  return f;
}

void write_log(const fs::path& file, const std::vector<Eigen::Isometry3d>& poses) {
  std::string s;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    s += std::to_string(i) + " " + std::to_string(i) + " " + std::to_string(i + 1) + "\n";
    const Eigen::Matrix4d m = poses[i].matrix();
    for (int r = 0; r < 4; ++r) {
      char line[200];
      std::snprintf(line, sizeof(line), "%.17g %.17g %.17g %.17g\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
      s += line;
    }
  }
  test::write_text(file, s);
}

TEST(RedwoodFusion, OverlappingFramesAgreeWithTrajectoryLog) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  const auto r = fuse_depth(*seq, wide(), 2);
  ASSERT_EQ(r.scans->scans.size(), 5u);
  EXPECT_GT(r.cloud->size(), 5u * 200000u);
  // The scans are the fused cloud, frame after frame: one copy of the points, every point in exactly one scan.
  EXPECT_EQ(r.scans->cloud.get(), r.cloud.get());
  std::size_t next = 0;
  for (const auto& scan : r.scans->scans) {
    EXPECT_EQ(scan.begin, next);
    EXPECT_GT(scan.end, scan.begin);
    next = scan.end;
  }
  EXPECT_EQ(next, r.cloud->size());
  for (int i = 0; i + 1 < 5; ++i) {
    const double m = median_nn(r.scans->points_of(i + 1), r.scans->points_of(i));
    EXPECT_LT(m, 0.01) << "frames " << i << " and " << i + 1;
  }
  EXPECT_LT(median_nn(r.scans->points_of(4), r.scans->points_of(0)), 0.01);
}

TEST(RedwoodFusion, TheCameraConventionIsCheckedNotAssumed) {
  // Read as world-to-camera instead, the same poses tear the frames apart: the agreement test above can fail.
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  std::vector<Eigen::Isometry3d> inverted;
  for (const auto& f : seq->frames) inverted.push_back(f.camera_to_world.inverse());
  const fs::path dir = test::fresh_dir("redwood_inverted");
  write_log(dir / "inverted.log", inverted);
  const auto bad = redwood_sequence(dir / "inverted.log");
  const auto r = fuse_depth(*bad, wide(), 2);
  EXPECT_GT(median_nn(r.scans->points_of(4), r.scans->points_of(0)), 0.02);
}

TEST(RedwoodFusion, ResultDoesNotDependOnThreadsOrChunks) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  FusionOptions a = wide();
  a.chunk_frames = 1;
  const auto one = fuse_depth(*seq, a, 1);
  FusionOptions b = wide();
  const auto two = fuse_depth(*seq, b, 2);
  ASSERT_EQ(one.cloud->size(), two.cloud->size());
  EXPECT_EQ(0, std::memcmp(one.cloud->points.data(), two.cloud->points.data(), one.cloud->size() * 12));
}

// The reduction (FusionOptions::voxel) against the unreduced fusion grouped here by PCL's voxel and averaged in
// double: the same voxels, each mean within float rounding; and frame by frame into one hashed map (a live run)
// against the whole walk sorted at once, bit for bit.
TEST(RedwoodFusion, VoxelReductionIsTheVoxelMeansWhateverTheOrder) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  FusionOptions plain = wide();
  const auto all = fuse_depth(*seq, plain, 2);
  FusionOptions o = wide();
  o.voxel = 0.01;
  o.scan_voxel = 0.05;
  const auto reduced = fuse_depth(*seq, o, 2);

  const float inv = 1.0f / 0.01f;
  std::map<std::array<std::int64_t, 3>, std::pair<Eigen::Vector3d, int>> groups;
  for (const auto& p : all.cloud->points) {
    auto& g = groups[{static_cast<std::int64_t>(std::floor(p.x() * inv)), static_cast<std::int64_t>(std::floor(p.y() * inv)),
                      static_cast<std::int64_t>(std::floor(p.z() * inv))}];
    if (g.second++ == 0) g.first.setZero();  // Eigen leaves a value-initialised vector unset
    g.first += p.cast<double>();
  }
  ASSERT_EQ(groups.size(), reduced.cloud->size());
  std::size_t at = 0;
  double worst = 0;
  // Both in PCL's order: x fastest, then y, then z.
  std::vector<std::pair<std::array<std::int64_t, 3>, Eigen::Vector3d>> expected;
  for (const auto& [k, g] : groups) expected.push_back({{k[2], k[1], k[0]}, g.first / g.second});
  std::sort(expected.begin(), expected.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& e : expected) worst = std::max(worst, (reduced.cloud->points[at++].cast<double>() - e.second).norm());
  EXPECT_LT(worst, 1e-6);
  EXPECT_EQ(all.points, reduced.points);

  // The scans: rays of their own, one per 5 cm voxel of each frame, far fewer than the points.
  ASSERT_EQ(reduced.scans->scans.size(), seq->frames.size());
  EXPECT_NE(reduced.scans->cloud.get(), reduced.cloud.get());
  EXPECT_LT(reduced.scans->points() * 4, all.cloud->size());

  VoxelMeans live(0.01);
  for (std::size_t i = 0; i < seq->frames.size(); ++i) {
    auto one = std::make_shared<DepthSequence>(*seq);
    one->frames = {seq->frames[i]};
    one->load = [seq, i](std::size_t, DepthImage& out) { seq->load(i, out); };
    const auto r = fuse_depth(*one, o, 1, {}, &live, true);
    EXPECT_EQ(r.cloud->size(), r.points) << "the delta is the frame's own points";
  }
  std::vector<Eigen::Vector3f> means;
  live.append_means(means);
  ASSERT_EQ(means.size(), reduced.cloud->size());
  EXPECT_EQ(0, std::memcmp(means.data(), reduced.cloud->points.data(), means.size() * 12));
}

// A pose's view is its sensor's cell and the way it looks: a step inside the cell or a turn inside the angle's bin
// is the same view, a step to the next cell or a half turn is not.
TEST(ScanViews, APoseIsNewOnlyWhereNoEarlierPoseStoodLookingTheSameWay) {
  ScanViews v(0.2, 15);
  const Eigen::Vector3d axis(0, 0, 1);
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() << 0.05, 0.05, 0.05;
  EXPECT_TRUE(v.fresh(p, axis));
  EXPECT_FALSE(v.fresh(p, axis));
  Eigen::Isometry3d q = p;
  q.translation().x() += 0.1;  // 0.15: the same cell
  q.linear() = Eigen::AngleAxisd(0.05, Eigen::Vector3d::UnitY()).toRotationMatrix();  // 2.9 degrees: the same bin
  EXPECT_FALSE(v.fresh(q, axis));
  q.translation().x() += 0.1;  // 0.25: the next cell
  EXPECT_TRUE(v.fresh(q, axis));
  Eigen::Isometry3d back = p;
  back.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_TRUE(v.fresh(back, axis));
  EXPECT_EQ(v.size(), 3u);
  EXPECT_THROW(ScanViews(0, 15), Error);
}

// The walk looped: a second pass over the same poses adds points to the cloud's means (the same voxels) but no
// ray, whether the walk is fused at once or frame by frame as it streams; the cloud is the one without the views.
TEST(RedwoodFusion, ALoopedWalkAddsNoScanAfterItsFirstLoop) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  const std::size_t n = seq->frames.size();
  auto looped = std::make_shared<DepthSequence>(*seq);
  for (std::size_t i = 0; i < n; ++i) looped->frames.push_back(seq->frames[i]);
  looped->load = [seq, n](std::size_t i, DepthImage& out) { seq->load(i % n, out); };
  FusionOptions o = wide();
  o.voxel = 0.01;
  o.scan_voxel = 0.05;
  const auto all = fuse_depth(*looped, o, 2);
  // Cells small enough that the five frames, a few centimetres apart, are five views.
  o.scan_view_cell = 0.005;
  o.scan_view_angle = 1;
  const auto viewed = fuse_depth(*looped, o, 2);
  ASSERT_EQ(viewed.scans->scans.size(), 2 * n);
  std::size_t first = 0;
  for (std::size_t i = 0; i < n; ++i) first += viewed.scans->points_of(i).size();
  for (std::size_t i = n; i < 2 * n; ++i) EXPECT_EQ(viewed.scans->points_of(i).size(), 0u) << "frame " << i;
  EXPECT_GT(first, 0u);
  EXPECT_EQ(viewed.scans->points(), first);
  EXPECT_EQ(all.scans->points(), 2 * first) << "without the views, the second loop's rays again";
  ASSERT_EQ(viewed.cloud->size(), all.cloud->size());
  EXPECT_EQ(0, std::memcmp(viewed.cloud->points.data(), all.cloud->points.data(), all.cloud->size() * 12));

  // Frame by frame, the views carried from call to call: the same scans.
  VoxelMeans live(0.01);
  ScanViews views(0.005, 1);
  std::size_t streamed = 0;
  for (std::size_t i = 0; i < 2 * n; ++i) {
    auto one = std::make_shared<DepthSequence>(*looped);
    one->frames = {looped->frames[i]};
    one->load = [looped, i](std::size_t, DepthImage& out) { looped->load(i, out); };
    const auto r = fuse_depth(*one, o, 1, {}, &live, true, &views);
    EXPECT_EQ(r.scans->points(), viewed.scans->points_of(i).size()) << "frame " << i;
    streamed += r.scans->points();
  }
  EXPECT_EQ(streamed, first);

  o.voxel = 0;
  EXPECT_THROW(fuse_depth(*looped, o, 2), Error) << "without voxel the scans' points are the cloud";
}

TEST(RedwoodFusion, AVoxelReductionNamesThePointBeyondItsReach) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  auto far = std::make_shared<DepthSequence>(*seq);
  far->frames[3].camera_to_world.translation().x() += 2e4;  // 20 km: beyond 2^20 voxels of 1 cm
  FusionOptions o = wide();
  o.voxel = 0.01;
  try {
    fuse_depth(*far, o, 2);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(far->frames[3].source + ": point ("), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("beyond the reach of 0.01 m voxels"), std::string::npos) << e.what();
  }
}

TEST(RedwoodFusion, RangeCutOffAndStride) {
  const auto seq = redwood_sequence(redwood() / "trajectory.log");
  FusionOptions f;  // the paper's 1 m to 3.3 m
  const auto r = fuse_depth(*seq, f, 2);
  for (std::size_t s = 0; s < 5; ++s)
    for (const auto& p : r.scans->points_of(s)) {
      const double range = (p.cast<double>() - r.scans->scans[s].origin).norm();
      ASSERT_GE(range, 1.0 - 1e-4);
      ASSERT_LE(range, 3.3 + 1e-4);
    }
  FusionOptions g = f;
  g.stride = 2;
  const auto q = fuse_depth(*seq, g, 2);
  EXPECT_NEAR(static_cast<double>(q.cloud->size()) / r.cloud->size(), 0.25, 0.02);
  EXPECT_EQ(q.pixels, 5u * 320u * 240u);
}

TEST(RedwoodFusion, IcpUndoesAPerturbedDevicePose) {
  const auto truth = redwood_sequence(redwood() / "trajectory.log");
  std::vector<Eigen::Isometry3d> noisy;
  for (std::size_t i = 0; i < truth->frames.size(); ++i) {
    Eigen::Isometry3d e = Eigen::Isometry3d::Identity();
    if (i > 0) {
      e.linear() = Eigen::AngleAxisd(0.8 * M_PI / 180.0, Eigen::Vector3d(0.3, 1, 0.2).normalized()).toRotationMatrix();
      e.translation() = Eigen::Vector3d(0.015, -0.01, 0.012) * (i % 2 ? 1.0 : -1.0);
    }
    noisy.push_back(e * truth->frames[i].camera_to_world);
  }
  const fs::path dir = test::fresh_dir("redwood_noisy");
  write_log(dir / "noisy.log", noisy);
  const auto seq = redwood_sequence(dir / "noisy.log");
  FusionOptions f = wide();
  f.icp = true;
  const auto r = fuse_depth(*seq, f, 2);
  EXPECT_FALSE(r.corrections[0].registered);
  for (std::size_t i = 1; i < 5; ++i) {
    EXPECT_TRUE(r.corrections[i].registered);
    const Eigen::Isometry3d err = r.poses[i] * truth->frames[i].camera_to_world.inverse();
    const double angle = Eigen::AngleAxisd(err.linear()).angle() * 180.0 / M_PI;
    // Position error at the scene (about 2 m ahead) counts the rotation in too.
    const Eigen::Vector3d ahead = truth->frames[i].camera_to_world * Eigen::Vector3d(0, 0, 2);
    EXPECT_LT((err * ahead - ahead).norm(), 0.005) << "frame " << i;
    EXPECT_LT(angle, 0.25) << "frame " << i;
    EXPECT_GT(r.corrections[i].translation, 0.005) << "frame " << i;
  }
  const auto untouched = fuse_depth(*truth, f, 2);
  for (std::size_t i = 1; i < 5; ++i) EXPECT_LT(untouched.corrections[i].angle, 0.1) << "frame " << i;
}

}  // namespace
}  // namespace cellmap::mapping
