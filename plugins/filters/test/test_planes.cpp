#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "pcl_reference.hpp"
#include "planes_node.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

// Angle between the planes' normals in degrees and the offset gap in m, for the same orientation.
std::pair<double, double> plane_gap(Eigen::Vector4d a, Eigen::Vector4d b) {
  a /= a.head<3>().norm();
  b /= b.head<3>().norm();
  if (a.head<3>().dot(b.head<3>()) < 0) b = -b;
  const double angle = std::acos(std::min(1.0, a.head<3>().dot(b.head<3>()))) * 180.0 / M_PI;
  return {angle, std::abs(a[3] - b[3])};
}

void expect_largest_plane_like_pcl(const std::string& file) {
  const auto t = test::load_test_cloud(file);
  std::size_t pcl_inliers = 0;
  const Eigen::Vector4d ref = test::pcl_plane(t.pcl, 0.01, 1000, &pcl_inliers);
  ASSERT_GT(pcl_inliers, t.pcl->size() / 5) << file;
  PlanesOptions o;
  o.distance = 0.01;
  o.threads = 2;
  const auto planes = detect_planes(t.ours.points, o);
  ASSERT_EQ(planes.size(), 1u) << file;
  const auto [angle, offset] = plane_gap(planes[0].coefficients, ref);
  EXPECT_LT(angle, 1.0) << file;
  EXPECT_LT(offset, 0.002) << file;
  EXPECT_NEAR(static_cast<double>(planes[0].inliers), static_cast<double>(pcl_inliers), 0.02 * pcl_inliers) << file;
}

}  // namespace

TEST(Planes, FindsTheSacPlaneTestPlaneLikePcl) { expect_largest_plane_like_pcl("sac_plane_test.pcd"); }
TEST(Planes, FindsTheTableInTableSceneLikePcl) { expect_largest_plane_like_pcl("table_scene_mug_stereo_textured.pcd"); }

TEST(Planes, FindsThreeKnownPlanesLargestFirstAndProjects) {
  // Floor z = 0 (6000 points), wall x = 2 (3000), table top z = 0.75 (1500), noise 2 mm.
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.002f);
  auto cloud = std::make_shared<PointCloud>();
  for (int i = 0; i < 6000; ++i) cloud->points.emplace_back(2 * u(rng) - 0.0f, 3 * u(rng), noise(rng));
  for (int i = 0; i < 3000; ++i) cloud->points.emplace_back(2 + noise(rng), 3 * u(rng), 0.1f + 2 * u(rng));
  for (int i = 0; i < 1500; ++i) cloud->points.emplace_back(0.5f + 0.8f * u(rng), 0.5f + 0.6f * u(rng), 0.75f + noise(rng));
  cellmap::testing::TestContext h;
  h.set(PlanesNode::kCloud, cloud);
  cellmap::testing::make_node<PlanesNode>({{"max_planes", std::int64_t(5)}, {"min_inliers", std::int64_t(500)}})->run(h);
  EXPECT_EQ(std::get<std::int64_t>(h.metrics.at("planes")), 3);
  const auto n0 = std::get<std::vector<double>>(h.metrics.at("plane_0_normal"));
  const auto n1 = std::get<std::vector<double>>(h.metrics.at("plane_1_normal"));
  const auto n2 = std::get<std::vector<double>>(h.metrics.at("plane_2_normal"));
  EXPECT_GT(n0[2], 0.9999);  // floor through the origin: up
  EXPECT_NEAR(n0[3], 0.0, 0.001);
  EXPECT_GT(std::abs(n1[0]), 0.9999);
  EXPECT_NEAR(std::abs(n1[3]), 2.0, 0.001);
  EXPECT_GT(std::abs(n2[2]), 0.9999);
  EXPECT_NEAR(std::abs(n2[3]), 0.75, 0.001);
  EXPECT_GT(std::get<std::int64_t>(h.metrics.at("plane_0_inliers")), 5900);
  // Floor points are projected: their height is now exactly the plane's.
  const auto out = h.out(PlanesNode::kCloudOut);
  for (int i = 0; i < 100; ++i) {
    const auto& p = out->points[i];
    if (p.x() > 1.9f) continue;  // nearer the wall: projected onto it instead
    EXPECT_NEAR(n0[0] * p.x() + n0[1] * p.y() + n0[2] * p.z() + n0[3], 0.0, 1e-5);
  }
  EXPECT_GT(std::get<std::int64_t>(h.metrics.at("projected")), 10000);
}

TEST(Planes, SameResultWithOneOrTwoThreads) {
  const auto t = test::load_test_cloud("table_scene_mug_stereo_textured.pcd");
  PlanesOptions o;
  o.max_planes = 2;
  o.threads = 1;
  const auto a = detect_planes(t.ours.points, o);
  o.threads = 2;
  const auto b = detect_planes(t.ours.points, o);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].inliers, b[i].inliers);
    EXPECT_LT((a[i].coefficients - b[i].coefficients).norm(), 1e-9);
  }
}
