#include <algorithm>
#include <random>
#include <set>

#include <gtest/gtest.h>
#include <omp.h>
#include <pcl/filters/voxel_grid.h>

#include "cellmap/pcl.hpp"
#include "harness.hpp"
#include "voxel_grid_node.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

void expect_same_as_pcl(const std::string& file, double leaf) {
  auto t = test::load_test_cloud(file);
  pcl::VoxelGrid<pcl::PointXYZ> vg;
  vg.setInputCloud(t.pcl);
  vg.setLeafSize(static_cast<float>(leaf), static_cast<float>(leaf), static_cast<float>(leaf));
  pcl::PointCloud<pcl::PointXYZ> ref;
  vg.filter(ref);
  ASSERT_LT(ref.size(), t.pcl->size()) << "PCL must downsample here for the comparison to mean anything";
  VoxelGridOptions two;  // both threads and the buckets even on these small clouds, so those paths are compared
  two.leaf = leaf;
  two.threads = 2;
  two.two_thread_points = 0;
  two.bucket_points = 0;
  VoxelGridStats stats;
  const auto ours = voxel_grid(t.ours, two, &stats);
  ASSERT_EQ(ours.size(), ref.size()) << file;
  ASSERT_TRUE(stats.buckets) << file;
  // The full sort on one and two threads, and the buckets on one: all give the same bits.
  for (const auto& [threads, bucket_points] : {std::pair{1, std::size_t(0)}, {1, SIZE_MAX}, {2, SIZE_MAX}}) {
    VoxelGridOptions other = two;
    other.threads = threads;
    other.bucket_points = bucket_points;
    const auto again = voxel_grid(t.ours, other, &stats);
    ASSERT_EQ(again.points.size(), ours.points.size()) << file;
    ASSERT_EQ(stats.buckets, bucket_points == 0) << file;
    EXPECT_TRUE(std::equal(again.points.begin(), again.points.end(), ours.points.begin()))
        << file << ": " << threads << " threads, " << (bucket_points ? "sorted" : "buckets") << " differ";
  }
  double worst = 0;
  for (std::size_t i = 0; i < ref.size(); ++i)
    worst = std::max(worst, (ours.points[i] - ref[i].getVector3fMap()).cast<double>().cwiseAbs().maxCoeff());
  EXPECT_LE(worst, 1e-6) << file << ": worst centroid difference";
}

PointCloud to_cloud(const std::vector<Eigen::Vector3f>& pts) {
  PointCloud c;
  c.points = pts;
  return c;
}

// Voxels of known centres with three points each well inside, and two far points: every voxel is known.
PointCloud known_voxels(double leaf, int voxels, float far, std::set<std::array<long, 3>>& truth) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<long> cell(-400, 400);
  std::vector<Eigen::Vector3f> pts;
  while (static_cast<int>(truth.size()) < voxels) {
    const std::array<long, 3> k{cell(rng), cell(rng), cell(rng)};
    if (!truth.insert(k).second) continue;
    for (int j = 0; j < 3; ++j) {
      const double off[3][3] = {{0.3, 0.5, 0.5}, {0.5, 0.3, 0.6}, {0.6, 0.6, 0.4}};
      pts.emplace_back(static_cast<float>((k[0] + off[j][0]) * leaf), static_cast<float>((k[1] + off[j][1]) * leaf),
                       static_cast<float>((k[2] + off[j][2]) * leaf));
    }
  }
  pts.emplace_back(far, far, far);
  pts.emplace_back(-far, -far, -far);
  return to_cloud(pts);
}

}  // namespace

TEST(VoxelGrid, SameVoxelsAndCentroidsAsPclOnTableScene) { expect_same_as_pcl("table_scene_mug_stereo_textured.pcd", 0.01); }
TEST(VoxelGrid, SameVoxelsAndCentroidsAsPclOnOffice) { expect_same_as_pcl("office1.pcd", 0.02); }
TEST(VoxelGrid, SameVoxelsAndCentroidsAsPclOnMilk) { expect_same_as_pcl("milk.pcd", 0.005); }

TEST(VoxelGrid, HugeExtentTinyLeafDownsamplesWherePclPassesThrough) {
  for (const float far : {1000.0f, 5.0e6f}) {
    const double leaf = 1e-3;
    std::set<std::array<long, 3>> truth;
    const auto cloud = known_voxels(leaf, 2000, far, truth);
    pcl::PointCloud<pcl::PointXYZ> ref;
    if (far < 2000) {
      pcl::VoxelGrid<pcl::PointXYZ> vg;
      vg.setInputCloud(to_pcl_xyz(cloud));
      vg.setLeafSize(leaf, leaf, leaf);
      vg.filter(ref);
    }
    // Beyond this PCL's own guard overflows int64, so only the first case says what PCL does.
    if (far < 2000) EXPECT_EQ(ref.size(), cloud.size()) << "PCL's overflow guard passes the cloud through";
    VoxelGridStats stats;
    VoxelGridOptions opt{leaf, false, 1, 2};
    opt.bucket_points = 0;  // asked for, but a key this wide (over 29 bits) must take the full sort
    const auto ours = voxel_grid(cloud, opt, &stats);
    ASSERT_EQ(ours.size(), truth.size() + 2) << "far " << far;
    EXPECT_EQ(stats.float_indexing, far < 2000) << "far " << far;
    EXPECT_FALSE(stats.buckets) << "far " << far;
    // Each near voxel's output is the mean of its three points.
    std::size_t checked = 0;
    for (const auto& p : ours.points) {
      if (p.cwiseAbs().maxCoeff() > 1) continue;
      const std::array<long, 3> k{static_cast<long>(std::floor(p.x() / leaf)), static_cast<long>(std::floor(p.y() / leaf)),
                                  static_cast<long>(std::floor(p.z() / leaf))};
      ASSERT_TRUE(truth.count(k));
      EXPECT_NEAR(p.x(), (k[0] + 1.4 / 3) * leaf, 2e-6);
      EXPECT_NEAR(p.z(), (k[2] + 0.5) * leaf, 2e-6);
      ++checked;
    }
    EXPECT_EQ(checked, truth.size());
  }
}

TEST(VoxelGrid, LeafTooSmallForTheCoordinatesIsAClearError) {
  const auto cloud = to_cloud({{0, 0, 0}, {1e5f, 0, 0}});
  try {
    voxel_grid(cloud, {1e-12, false, 1, 1});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("too small"), std::string::npos) << e.what();
  }
}

TEST(VoxelGrid, NearestRepresentativeIsAnInputPoint) {
  auto t = test::load_test_cloud("milk.pcd");
  const auto ours = voxel_grid(t.ours, {0.01, true, 1, 2});
  const auto centroids = voxel_grid(t.ours, {0.01, false, 1, 2});
  ASSERT_EQ(ours.size(), centroids.size());
  std::set<std::array<float, 3>> input;
  for (const auto& p : t.ours.points) input.insert({p.x(), p.y(), p.z()});
  for (std::size_t i = 0; i < ours.size(); ++i) {
    EXPECT_TRUE(input.count({ours.points[i].x(), ours.points[i].y(), ours.points[i].z()}));
    EXPECT_LT((ours.points[i] - centroids.points[i]).norm(), 0.01 * std::sqrt(3.0));
  }
}

TEST(VoxelGrid, NodeRejectsNanUnlessToldToDrop) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = {{0, 0, 0}, {0.001f, 0, 0}, {NAN, 0, 0}, {1, 1, 1}};
  {
    cellmap::testing::TestContext h;
    h.set(VoxelGridNode::kCloud, cloud);
    auto node = cellmap::testing::make_node<VoxelGridNode>({{"leaf", 0.1}});
    try {
      node->run(h);
      FAIL();
    } catch (const Error& e) {
      EXPECT_STREQ(e.what(), "input 'cloud': point 2 is not finite (nan 0 0); set nan: drop to remove such points");
    }
  }
  cellmap::testing::TestContext h;
  h.set(VoxelGridNode::kCloud, cloud);
  cellmap::testing::make_node<VoxelGridNode>({{"leaf", 0.1}, {"nan", std::string("drop")}})->run(h);
  EXPECT_EQ(h.out(VoxelGridNode::kCloudOut)->size(), 2u);
  EXPECT_EQ(std::get<std::int64_t>(h.metrics.at("nan_dropped")), 1);
  cellmap::testing::TestContext e;
  e.set(VoxelGridNode::kCloud, std::make_shared<PointCloud>());
  EXPECT_THROW(cellmap::testing::make_node<VoxelGridNode>()->run(e), Error);
}

// Few voxels: a key under 13 bits (one bucket), and more threads than buckets; then a team smaller than asked for
// (a nested region under max_active_levels 1 gets one thread). Every path gives the bits of the full sort on one.
TEST(VoxelGrid, BucketsAndSortAgreeOnOneBucketMoreThreadsAndAShortTeam) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.0f, 0.05f);
  std::vector<Eigen::Vector3f> pts(150000);  // over 2 x 65536: the radix sort asks for two threads
  for (auto& p : pts) p = {u(rng), u(rng), u(rng)};
  const PointCloud cloud = to_cloud(pts);
  VoxelGridOptions sorted;
  sorted.leaf = 0.01;  // 5 x 5 x 5 voxels: 7 bits
  sorted.bucket_points = SIZE_MAX;
  const auto ref = voxel_grid(cloud, sorted);
  ASSERT_EQ(ref.size(), 125u);
  VoxelGridStats stats;
  for (int threads : {1, 2, 3}) {
    for (std::size_t bucket_points : {std::size_t(0), SIZE_MAX}) {
      VoxelGridOptions o = sorted;
      o.threads = threads;
      o.bucket_points = bucket_points;
      o.two_thread_points = 0;
      const auto got = voxel_grid(cloud, o, &stats);
      ASSERT_EQ(stats.buckets, bucket_points == 0);
      ASSERT_EQ(got.size(), ref.size()) << threads << " threads";
      EXPECT_TRUE(std::equal(got.points.begin(), got.points.end(), ref.points.begin())) << threads << " threads";
      PointCloud nested;
      const int levels = omp_get_max_active_levels();
      omp_set_max_active_levels(1);
#pragma omp parallel num_threads(2)
      {
#pragma omp single
        nested = voxel_grid(cloud, o);
      }
      omp_set_max_active_levels(levels);
      ASSERT_EQ(nested.size(), ref.size()) << threads << " threads, nested";
      EXPECT_TRUE(std::equal(nested.points.begin(), nested.points.end(), ref.points.begin()))
          << threads << " threads, nested";
    }
  }
}
