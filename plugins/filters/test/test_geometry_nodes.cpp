#include <cmath>

#include <gtest/gtest.h>

#include "crop_node.hpp"
#include "harness.hpp"
#include "merge_node.hpp"
#include "transform_node.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

std::shared_ptr<PointCloud> grid_cloud() {
  auto c = std::make_shared<PointCloud>();
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z = -5; z <= 5; ++z) c->points.emplace_back(0.1f * x, 0.1f * y, 0.1f * z);
  return c;
}

std::size_t crop_count(const std::map<std::string, ParamValue>& params) {
  cellmap::testing::TestContext h;
  h.set(CropNode::kCloud, grid_cloud());
  cellmap::testing::make_node<CropNode>(params)->run(h);
  return h.out(CropNode::kCloudOut)->size();
}

}  // namespace

TEST(Crop, BoxSphereAndHalfSpaceKeepTheRightPoints) {
  using V = std::vector<double>;
  EXPECT_EQ(crop_count({{"min", V{-0.05, -0.05, -0.05}}, {"max", V{0.25, 0.25, 0.25}}}), 27u);
  EXPECT_EQ(crop_count({{"min", V{-0.05, -0.05, -0.05}}, {"max", V{0.25, 0.25, 0.25}}, {"keep", std::string("outside")}}),
            1331u - 27u);
  EXPECT_EQ(crop_count({{"shape", std::string("sphere")}, {"radius", 0.105}}), 7u);
  EXPECT_EQ(crop_count({{"shape", std::string("halfspace")}, {"plane", V{0, 0, 1, -0.05}}}), 6u * 121u);
  EXPECT_THROW(crop_count({{"shape", std::string("box")}, {"radius", 1.0}}), Error) << "radius is not read for a box";
}

TEST(Transform, HoloLensYUpBecomesZUpForCloudAndMesh) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}};
  cloud->normals = {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}};
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}};
  mesh->triangles = {{0, 1, 2}};
  cellmap::testing::TestContext h;
  h.set(TransformNode::kCloud, cloud);
  h.set(TransformNode::kMesh, mesh);
  cellmap::testing::make_node<TransformNode>({{"preset", std::string("y_up_to_z_up")}})->run(h);
  const auto c = h.out(TransformNode::kCloudOut);
  const auto m = h.out(TransformNode::kMeshOut);
  EXPECT_TRUE(c->points[0].isApprox(Eigen::Vector3f(0, 0, 1)));  // up stays up
  EXPECT_TRUE(c->points[1].isApprox(Eigen::Vector3f(0, 1, 0)));  // HoloLens forward is +y
  EXPECT_TRUE(c->points[2].isApprox(Eigen::Vector3f(1, 0, 0)));
  EXPECT_TRUE(c->normals[0].isApprox(Eigen::Vector3f(0, 0, 1)));
  EXPECT_TRUE(m->vertices[0].isApprox(Eigen::Vector3f(0, 0, 1)));
  EXPECT_TRUE(m->vertices[1].isApprox(Eigen::Vector3f(0, 1, 0)));
  // z_up_to_y_up undoes it.
  cellmap::testing::TestContext back;
  back.set(TransformNode::kCloud, c);
  cellmap::testing::make_node<TransformNode>({{"preset", std::string("z_up_to_y_up")}})->run(back);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_TRUE(back.out(TransformNode::kCloudOut)->points[i].isApprox(cloud->points[i]));
  EXPECT_TRUE(back.out(TransformNode::kMeshOut)->vertices.empty()) << "no mesh wired: empty mesh out";
}

TEST(Transform, RpyQuaternionAndMatrixAgree) {
  const double yaw = 0.7;
  using V = std::vector<double>;
  const auto a = cellmap::testing::make_node<TransformNode>({{"translation", V{1, 2, 3}}, {"rpy", V{0, 0, yaw}}})->transform();
  const auto b = cellmap::testing::make_node<TransformNode>(
                     {{"translation", V{1, 2, 3}}, {"quaternion", V{0, 0, std::sin(yaw / 2), std::cos(yaw / 2)}}})
                     ->transform();
  V m(16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = a.matrix()(r, c);
  const auto d = cellmap::testing::make_node<TransformNode>({{"matrix", m}})->transform();
  EXPECT_TRUE(a.matrix().isApprox(b.matrix(), 1e-12));
  EXPECT_TRUE(a.matrix().isApprox(d.matrix(), 1e-12));
  EXPECT_NEAR((a * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(1 + std::cos(yaw), 2 + std::sin(yaw), 3)).norm(), 0, 1e-12);
  EXPECT_THROW(cellmap::testing::make_node<TransformNode>({{"matrix", V(16, 1.0)}}), ParamError) << "not rigid";
  EXPECT_THROW(cellmap::testing::make_node<TransformNode>({{"matrix", m}, {"rpy", V{0, 0, 1}}}), ParamError);
  EXPECT_THROW(cellmap::testing::make_node<TransformNode>({{"rpy", V{0, 0, 1}}, {"quaternion", V{0, 0, 0, 1}}}), ParamError);
}

// The fuser's cloud and scans are one set of points: transformed once, shared by both outputs; scans of their
// own cloud are moved on their own; origins move with them; a subset renumbers the ranges.
TEST(Transform, ScansMoveWithTheirCloudAndShareIt) {
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = {{0, 1, 0}, {0, 0, -1}, {1, 0, 0}, {2, 0, 0}};
  auto scans = std::make_shared<ScanSet>();
  scans->cloud = cloud;
  scans->scans = {{Eigen::Vector3d(0, 1, 0), 0, 1}, {Eigen::Vector3d(0, 0, -1), 1, 4}};
  cellmap::testing::TestContext h;
  h.set(TransformNode::kCloud, cloud);
  h.set(TransformNode::kScans, scans);
  cellmap::testing::make_node<TransformNode>({{"preset", std::string("y_up_to_z_up")}, {"frame", std::string("map")}})->run(h);
  const auto c = h.out(TransformNode::kCloudOut);
  const auto s = h.out(TransformNode::kScansOut);
  EXPECT_EQ(s->cloud.get(), c.get()) << "one copy of the points";
  EXPECT_EQ(s->frame, "map");
  EXPECT_TRUE(s->scans[0].origin.isApprox(Eigen::Vector3d(0, 0, 1)));
  EXPECT_TRUE(s->scans[1].origin.isApprox(Eigen::Vector3d(0, 1, 0)));
  EXPECT_TRUE(s->points_of(1)[0].isApprox(Eigen::Vector3f(0, 1, 0)));
  // Scans alone: their own cloud is moved.
  cellmap::testing::TestContext alone;
  alone.set(TransformNode::kScans, scans);
  cellmap::testing::make_node<TransformNode>({{"translation", std::vector<double>{1, 0, 0}}})->run(alone);
  const auto moved = alone.out(TransformNode::kScansOut);
  EXPECT_TRUE(moved->points_of(1)[2].isApprox(Eigen::Vector3f(3, 0, 0)));
  EXPECT_TRUE(alone.out(TransformNode::kCloudOut)->empty());
  const ScanSet kept = moved->subset({1, 0, 1, 1});
  ASSERT_EQ(kept.scans.size(), 2u);
  EXPECT_EQ(kept.points_of(0).size(), 1u);
  EXPECT_EQ(kept.points_of(1).size(), 2u);
  EXPECT_TRUE(kept.points_of(1)[0].isApprox(Eigen::Vector3f(2, 0, 0)));
  EXPECT_THROW(moved->subset({1, 0}), Error);
}

TEST(Transform, NeedsAnInput) {
  cellmap::testing::TestContext h;
  EXPECT_THROW(cellmap::testing::make_node<TransformNode>()->run(h), Error);
}

TEST(Merge, ConcatenatesAndRefusesMixedFrames) {
  auto a = grid_cloud();
  auto b = grid_cloud();
  b->colors.assign(b->size(), 0xff0000u);
  cellmap::testing::TestContext h;
  h.set(MergeNode::kClouds, a);
  h.set(MergeNode::kClouds, b);
  cellmap::testing::make_node<MergeNode>()->run(h);
  EXPECT_EQ(h.out(MergeNode::kCloud)->size(), 2 * 1331u);
  EXPECT_FALSE(h.out(MergeNode::kCloud)->has_colors()) << "only one part had colours";
  auto c = grid_cloud();
  c->frame = "hololens";
  cellmap::testing::TestContext bad;
  bad.set(MergeNode::kClouds, a);
  bad.set(MergeNode::kClouds, c);
  try {
    cellmap::testing::make_node<MergeNode>()->run(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "input 'clouds': cloud 1 is in frame 'hololens', cloud 0 in 'map'");
  }
}

TEST(Merge, NanPolicyPerInput) {
  auto a = grid_cloud();
  a->points[3] = {0, NAN, 0};
  cellmap::testing::TestContext h;
  h.set(MergeNode::kClouds, grid_cloud());
  h.set(MergeNode::kClouds, a);
  try {
    cellmap::testing::make_node<MergeNode>()->run(h);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("input 'clouds[1]': point 3 is not finite"), std::string::npos) << e.what();
  }
}
