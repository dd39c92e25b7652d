#include <atomic>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "harness.hpp"
#include "mls_node.hpp"
#include "pcl_reference.hpp"
#include "planes_node.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

double rms_to_plane(const std::vector<Eigen::Vector3f>& pts, const Eigen::Vector4d& c, double within) {
  double s = 0;
  std::size_t n = 0;
  for (const auto& p : pts) {
    const double d = c.head<3>().dot(p.cast<double>()) + c[3];
    if (std::abs(d) > within) continue;
    s += d * d;
    ++n;
  }
  return std::sqrt(s / static_cast<double>(n));
}

struct Compared {
  double rms_ours, rms_pcl, worst_gap;
};

Compared compare_with_pcl(const test::TestCloud& t, double radius, int order) {
  pcl::PointIndices src;
  const auto ref = test::pcl_mls(t.pcl, radius, order, &src);
  const auto ours = mls_smooth(t.ours, {radius, order, false, 2});
  EXPECT_EQ(ours.cloud.size(), ref.size());
  EXPECT_EQ(ours.source.size(), src.indices.size());
  Compared c{0, 0, 0};
  const std::size_t n = std::min(ours.cloud.size(), ref.size());
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(static_cast<int>(ours.source[i]), src.indices[i]);
    const Eigen::Vector3f in = t.ours.points[ours.source[i]];
    c.rms_ours += (ours.cloud.points[i] - in).cast<double>().squaredNorm();
    c.rms_pcl += (ref[i].getVector3fMap() - in).cast<double>().squaredNorm();
    c.worst_gap = std::max(c.worst_gap, static_cast<double>((ours.cloud.points[i] - ref[i].getVector3fMap()).norm()));
  }
  c.rms_ours = std::sqrt(c.rms_ours / n);
  c.rms_pcl = std::sqrt(c.rms_pcl / n);
  return c;
}

}  // namespace

TEST(Mls, MovesPointsAsPclDoesAndFlattensTheSacPlane) {
  const auto t = test::load_test_cloud("sac_plane_test.pcd");
  const auto c = compare_with_pcl(t, 0.05, 2);
  RecordProperty("rms_displacement_ours", std::to_string(c.rms_ours));
  RecordProperty("rms_displacement_pcl", std::to_string(c.rms_pcl));
  EXPECT_GT(c.rms_pcl, 1e-4) << "MLS must move points here";
  EXPECT_NEAR(c.rms_ours, c.rms_pcl, 0.01 * c.rms_pcl);
  EXPECT_LT(c.worst_gap, 1e-4);
  // The known plane: PCL's RANSAC fit. Smoothing must bring the points closer to it.
  const Eigen::Vector4d plane = test::pcl_plane(t.pcl, 0.01, 1000, nullptr);
  const auto ours = mls_smooth(t.ours, {0.05, 2, false, 2});
  const auto ref = test::pcl_mls(t.pcl, 0.05, 2, nullptr);
  std::vector<Eigen::Vector3f> ref_pts;
  for (const auto& p : ref) ref_pts.push_back(p.getVector3fMap());
  const double before = rms_to_plane(t.ours.points, plane, 0.01), after = rms_to_plane(ours.cloud.points, plane, 0.01);
  const double after_pcl = rms_to_plane(ref_pts, plane, 0.01);
  RecordProperty("plane_residual_before", std::to_string(before));
  RecordProperty("plane_residual_after", std::to_string(after));
  RecordProperty("plane_residual_after_pcl", std::to_string(after_pcl));
  std::printf("sac_plane_test MLS 5 cm order 2: rms displacement ours %.6f pcl %.6f; residual to plane %.6f -> ours %.6f, pcl %.6f\n",
              c.rms_ours, c.rms_pcl, before, after, after_pcl);
  EXPECT_LT(after, 0.95 * before);
  EXPECT_NEAR(after, after_pcl, 0.01 * after_pcl);
}

TEST(Mls, MovesPointsAsPclDoesOnMilk) {
  const auto t = test::load_test_cloud("milk.pcd");
  const auto c = compare_with_pcl(t, 0.01, 2);
  EXPECT_GT(c.rms_pcl, 1e-5);
  EXPECT_NEAR(c.rms_ours, c.rms_pcl, 0.01 * c.rms_pcl);
  EXPECT_LT(c.worst_gap, 1e-4);
}

// A stop asked for partway (a live pass abandoned at the walk's end) skips the blocks left and throws Cancelled;
// never asked, the same cloud smooths in full.
TEST(Mls, AStopSkipsTheBlocksLeftAndThrowsCancelled) {
  // A wavy sheet of 2 m x 2 m at 5 mm: thousands of 1 cm cells, so many blocks.
  PointCloud sheet;
  for (int i = 0; i < 400; ++i)
    for (int j = 0; j < 400; ++j)
      sheet.points.emplace_back(i * 0.005f, j * 0.005f, 0.002f * std::sin(i * 0.3f) * std::cos(j * 0.2f));
  MlsOptions o;
  o.radius = 0.01;
  o.threads = 2;
  std::atomic<int> asked{0};
  o.stop = [&asked] { return ++asked > 3; };
  EXPECT_THROW(mls_smooth(sheet, o), Cancelled);
  const int when_stopped = asked.load();
  o.stop = [&asked] { return ++asked < 0; };
  asked = 0;
  const auto full = mls_smooth(sheet, o);
  EXPECT_GT(full.cloud.size(), 0u);
  EXPECT_GT(asked.load(), when_stopped) << "the stopped run asked fewer times: it skipped blocks";
}

TEST(Mls, OrderOneProjectsOnThePlaneLikePcl) {
  const auto t = test::load_test_cloud("milk.pcd");
  const auto c = compare_with_pcl(t, 0.01, 1);
  EXPECT_NEAR(c.rms_ours, c.rms_pcl, 0.01 * c.rms_pcl);
}

TEST(Mls, NodeOutputsNormals) {
  auto in = std::make_shared<PointCloud>(test::load_test_cloud("milk.pcd").ours);
  cellmap::testing::TestContext h;
  h.set(MlsNode::kCloud, in);
  cellmap::testing::make_node<MlsNode>({{"radius", 0.01}, {"normals", true}})->run(h);
  const auto out = h.out(MlsNode::kCloudOut);
  ASSERT_TRUE(out->has_normals());
  for (const auto& n : out->normals) ASSERT_NEAR(n.norm(), 1.0f, 1e-4f);
  EXPECT_GT(std::get<double>(h.metrics.at("rms_displacement")), 0.0);
}
