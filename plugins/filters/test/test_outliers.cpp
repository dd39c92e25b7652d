#include <gtest/gtest.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>

#include "harness.hpp"
#include "radius_outlier_node.hpp"
#include "statistical_outlier.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

std::vector<int> kept_indices(const std::vector<std::uint8_t>& keep) {
  std::vector<int> out;
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) out.push_back(static_cast<int>(i));
  return out;
}

void expect_radius_like_pcl(const std::string& file, double radius, int min_neighbors) {
  auto t = test::load_test_cloud(file);
  pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
  ror.setInputCloud(t.pcl);
  ror.setRadiusSearch(radius);
  ror.setMinNeighborsInRadius(min_neighbors);
  pcl::Indices ref;
  ror.filter(ref);
  const auto ours = kept_indices(radius_outlier_keep(t.ours.points, {radius, min_neighbors, 2}));
  ASSERT_GT(t.pcl->size() - ref.size(), 10u) << file << ": PCL must remove some points for the test to mean anything";
  ASSERT_EQ(ours.size(), ref.size()) << file;
  EXPECT_TRUE(std::equal(ours.begin(), ours.end(), ref.begin())) << file << ": same count, different points";
}

void expect_statistical_like_pcl(const std::string& file, int k, double std_mul) {
  auto t = test::load_test_cloud(file);
  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> sor;
  sor.setInputCloud(t.pcl);
  sor.setMeanK(k);
  sor.setStddevMulThresh(std_mul);
  pcl::Indices ref;
  sor.filter(ref);
  const auto r = statistical_outlier(t.ours.points, {k, std_mul, 2});
  const auto ours = kept_indices(r.keep);
  ASSERT_GT(t.pcl->size() - ref.size(), 10u) << file;
  ASSERT_EQ(ours.size(), ref.size()) << file;
  EXPECT_TRUE(std::equal(ours.begin(), ours.end(), ref.begin())) << file;
}

}  // namespace

TEST(RadiusOutlier, KeepsExactlyPclsSetOnTableScene) { expect_radius_like_pcl("table_scene_mug_stereo_textured.pcd", 0.01, 9); }
TEST(RadiusOutlier, KeepsExactlyPclsSetOnOffice) { expect_radius_like_pcl("office1.pcd", 0.02, 9); }
TEST(RadiusOutlier, KeepsExactlyPclsSetOnMilk) { expect_radius_like_pcl("milk.pcd", 0.004, 9); }
TEST(RadiusOutlier, KeepsExactlyPclsSetOnSacPlaneTest) { expect_radius_like_pcl("sac_plane_test.pcd", 0.02, 9); }

TEST(StatisticalOutlier, KeepsPclsSetOnTableScene) { expect_statistical_like_pcl("table_scene_mug_stereo_textured.pcd", 50, 1.0); }
TEST(StatisticalOutlier, KeepsPclsSetOnMilk) { expect_statistical_like_pcl("milk.pcd", 20, 0.5); }
TEST(StatisticalOutlier, KeepsPclsSetOnSacPlaneTest) { expect_statistical_like_pcl("sac_plane_test.pcd", 8, 1.0); }

TEST(StatisticalOutlier, TooFewPointsIsAClearError) {
  std::vector<Eigen::Vector3f> pts(5, Eigen::Vector3f::Zero());
  EXPECT_THROW(statistical_outlier(pts, {50, 1.0, 1}), Error);
}

TEST(RadiusOutlier, NodeRemovesAnIsolatedPoint) {
  auto cloud = std::make_shared<PointCloud>();
  for (int i = 0; i < 20; ++i) cloud->points.emplace_back(0.001f * i, 0, 0);
  cloud->points.emplace_back(5, 5, 5);
  cellmap::testing::TestContext h;
  h.set(RadiusOutlierNode::kCloud, cloud);
  cellmap::testing::make_node<RadiusOutlierNode>({{"radius", 0.05}, {"min_neighbors", std::int64_t(9)}})->run(h);
  EXPECT_EQ(h.out(RadiusOutlierNode::kCloudOut)->size(), 20u);
  EXPECT_EQ(std::get<std::int64_t>(h.metrics.at("removed")), 1);
}
