// The robot_inside oracle (ray parity per part) on shapes whose inside is known by construction.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <random>

#include "robot_inside.hpp"

using namespace cellmap;
using namespace cellmap::eval;

namespace {

// An axis-aligned box as 12 triangles, outward-facing, with its own 8 vertices (appended to `mesh`).
void add_box(TriangleMesh& mesh, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, bool flip = false) {
  const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
  for (int i = 0; i < 8; ++i)
    mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  const std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                      {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces)
    mesh.triangles.push_back(flip ? std::array<std::uint32_t, 3>{base + f[0], base + f[2], base + f[1]}
                                  : std::array<std::uint32_t, 3>{base + f[0], base + f[1], base + f[2]});
}

RobotModel robot_of(std::vector<LinkShape> shapes, const Eigen::Isometry3d& link_pose = Eigen::Isometry3d::Identity()) {
  RobotModel r;
  r.base_frame = "base_link";
  RobotLink l;
  l.name = "base_link";
  l.pose = link_pose;
  l.shapes = std::move(shapes);
  r.links.push_back(std::move(l));
  return r;
}

LinkShape mesh_shape(std::shared_ptr<TriangleMesh> m) {
  LinkShape s;
  s.kind = LinkShape::Kind::Mesh;
  s.mesh = std::move(m);
  return s;
}

}  // namespace

TEST(RobotInside, MeshBoxAgreesWithItsCoordinatesAtRandomPoints) {
  auto m = std::make_shared<TriangleMesh>();
  add_box(*m, {-0.1f, -0.2f, 0.0f}, {0.3f, 0.1f, 0.5f});
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.5, -0.2, 0.8);
  const RobotInsideOracle oracle(robot_of({mesh_shape(m)}, pose));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.7);
  int inside = 0, wrong = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));  // box frame
    const bool truth = q.x() > -0.1 && q.x() < 0.3 && q.y() > -0.2 && q.y() < 0.1 && q.z() > 0 && q.z() < 0.5;
    inside += truth;
    wrong += oracle.inside(pose * q) != truth;
  }
  EXPECT_GT(inside, 1000);
  EXPECT_EQ(wrong, 0);
}

TEST(RobotInside, OverlappingPartsDoNotCancelAndInwardFacesStillHold) {
  // Two boxes sharing a slab (a shell and a bolt through it): inside the overlap, each ray crosses both twice
  // over; parity over the whole mesh would call it outside. One part faces inwards: parity does not care.
  auto m = std::make_shared<TriangleMesh>();
  add_box(*m, {0, 0, 0}, {0.2f, 0.2f, 0.2f});
  add_box(*m, {0.1f, 0.05f, 0.05f}, {0.4f, 0.15f, 0.15f}, true);
  const RobotInsideOracle oracle(robot_of({mesh_shape(m)}));
  EXPECT_TRUE(oracle.inside({0.15, 0.1, 0.1}));   // both
  EXPECT_TRUE(oracle.inside({0.05, 0.1, 0.1}));   // the first only
  EXPECT_TRUE(oracle.inside({0.3, 0.1, 0.1}));    // the second only
  EXPECT_FALSE(oracle.inside({0.3, 0.18, 0.1}));  // beside the second, within the bounds
  EXPECT_FALSE(oracle.inside({0.3, 0.1, 0.19}));
}

TEST(RobotInside, PrimitivesByTheirUrdfConventions) {
  LinkShape box, cyl, sphere;
  box.kind = LinkShape::Kind::Box;
  box.size = {0.2, 0.4, 0.6};
  box.origin.translation() = Eigen::Vector3d(1, 0, 0);
  cyl.kind = LinkShape::Kind::Cylinder;  // along z, centred
  cyl.size = {0.1, 0.4, 0};
  cyl.origin.translation() = Eigen::Vector3d(0, 1, 0);
  cyl.origin.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();  // along -y
  sphere.kind = LinkShape::Kind::Sphere;
  sphere.size = {0.15, 0, 0};
  sphere.origin.translation() = Eigen::Vector3d(0, 0, 1);
  const RobotInsideOracle oracle(robot_of({box, cyl, sphere}));
  EXPECT_TRUE(oracle.inside({1.09, 0.19, 0.29}));
  EXPECT_FALSE(oracle.inside({1.11, 0, 0}));
  EXPECT_TRUE(oracle.inside({0.0, 1.19, 0.09}));
  EXPECT_FALSE(oracle.inside({0.0, 1.21, 0.0}));
  EXPECT_FALSE(oracle.inside({0.0, 1.0, 0.11}));
  EXPECT_TRUE(oracle.inside({0.1, 0.1, 1.0}));
  EXPECT_FALSE(oracle.inside({0.11, 0.11, 1.0}));
}

TEST(RobotInside, CountsOccupiedVoxelsHoldingARobotPointOnly) {
  // A 10 cm cube at the origin in a 5 cm map: the 8 voxels it fills, not the voxels touching its faces, not a
  // free voxel; in a pruned map (eight 20 cm leaves), each leaf counted by its finest voxels.
  auto m = std::make_shared<TriangleMesh>();
  add_box(*m, {-0.05f, -0.05f, -0.05f}, {0.05f, 0.05f, 0.05f});
  const RobotInsideOracle oracle(robot_of({mesh_shape(m)}));
  octomap::OcTree tree(0.05);
  for (double x = -0.125; x < 0.15; x += 0.05)
    for (double y = -0.125; y < 0.15; y += 0.05)
      for (double z = -0.125; z < 0.15; z += 0.05) tree.updateNode(octomap::point3d(x, y, z), true);
  EXPECT_EQ(voxels_inside_robot(tree, oracle, 4), 8u);
  tree.setNodeValue(octomap::point3d(0.025, 0.025, 0.025), -2.0f);  // free
  EXPECT_EQ(voxels_inside_robot(tree, oracle, 4), 7u);

  octomap::OcTree block(0.05);
  for (double x = -0.175; x < 0.2; x += 0.05)
    for (double y = -0.175; y < 0.2; y += 0.05)
      for (double z = -0.175; z < 0.2; z += 0.05) block.updateNode(octomap::point3d(x, y, z), true);
  block.prune();
  EXPECT_EQ(voxels_inside_robot(block, oracle, 4), 8u);
}
