#include <gtest/gtest.h>

#include "registration.hpp"
#include "sampling.hpp"
#include "self_filter.hpp"
#include "self_filter_node.hpp"
#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/testing.hpp"
#include "trials.hpp"

namespace cellmap::robot::test {
namespace {
using kit::InflatedShape;
using kit::point_triangle_distance;
using cellmap::testing::make_node;
using cellmap::testing::TestContext;

TEST(SelfFilter, InflatedPrimitivesFollowRobotBodyFilter) {
  LinkShape box;
  box.kind = LinkShape::Kind::Box;
  box.size = Eigen::Vector3d(0.2, 0.4, 0.6);
  const InflatedShape b(box, Eigen::Isometry3d::Identity(), 0.05, 2.0);  // half-extents 0.25, 0.45, 0.65
  EXPECT_TRUE(b.contains({0.249, 0, 0}));
  EXPECT_FALSE(b.contains({0.251, 0, 0}));
  EXPECT_TRUE(b.contains({0, -0.449, 0.649}));
  LinkShape cyl;
  cyl.kind = LinkShape::Kind::Cylinder;
  cyl.size = Eigen::Vector3d(0.1, 0.4, 0);
  const InflatedShape c(cyl, Eigen::Isometry3d(Eigen::Translation3d(1, 0, 0)), 0.01, 1.0);  // r 0.11, half 0.21
  EXPECT_TRUE(c.contains({1.109, 0, 0.209}));
  EXPECT_FALSE(c.contains({1.111, 0, 0}));
  EXPECT_FALSE(c.contains({1, 0, 0.211}));
  LinkShape sph;
  sph.kind = LinkShape::Kind::Sphere;
  sph.size = Eigen::Vector3d(0.1, 0, 0);
  const InflatedShape s(sph, Eigen::Isometry3d::Identity(), 0.02, 1.5);  // r 0.17
  EXPECT_TRUE(s.contains({0.169, 0, 0}));
  EXPECT_FALSE(s.contains({0, 0.171, 0}));
  EXPECT_NEAR(point_triangle_distance({0.5, 0.5, 1}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), std::sqrt(1.0), 1e-12);
  EXPECT_NEAR(point_triangle_distance({2, 0, 0}, {0, 0, 0}, {1, 0, 0}, {0, 1, 0}), 1.0, 1e-12);
}

TEST(SelfFilter, TetrahedronInsideScaleAndPadding) {
  // Right-angled tetrahedron, legs 0.1: inside is x, y, z >= 0 and x + y + z <= 0.1.
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->vertices = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0, 0, 0.1f}};
  mesh->triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  LinkShape s;
  s.kind = LinkShape::Kind::Mesh;
  s.mesh = mesh;
  const InflatedShape bare(s, Eigen::Isometry3d::Identity(), 0.0, 1.0);
  EXPECT_TRUE(bare.contains({0.02, 0.02, 0.02}));
  EXPECT_TRUE(bare.contains({0.001, 0.001, 0.097}));
  EXPECT_FALSE(bare.contains({0.04, 0.04, 0.04}));
  EXPECT_FALSE(bare.contains({-0.001, 0.02, 0.02}));
  const InflatedShape padded(s, Eigen::Isometry3d::Identity(), 0.01, 1.0);
  EXPECT_TRUE(padded.contains({-0.0099, 0.02, 0.02}));
  EXPECT_FALSE(padded.contains({-0.0101, 0.02, 0.02}));
  EXPECT_TRUE(padded.contains({-0.007, -0.007, 0.02}));   // 9.9 mm from the edge
  EXPECT_FALSE(padded.contains({-0.0072, -0.0072, 0.02}));  // 10.2 mm
  // Scale 2 about the vertex centroid (0.025, 0.025, 0.025): the far corner moves to (0.175, -0.025, -0.025).
  const InflatedShape scaled(s, Eigen::Isometry3d::Identity(), 0.0, 2.0);
  EXPECT_TRUE(scaled.contains({0.17, -0.0245, -0.0245}));
  EXPECT_FALSE(bare.contains({0.17, -0.0245, -0.0245}));
}

TEST(SelfFilter, MeshInsideAndPadding) {
  const auto robot = pose_robot(load_urdf(ur5_urdf(), Geometry::Collision, example_packages()), {});
  // Link by link (UR's collision meshes are closed, outward shells): points 2 mm inside the surface are inside; 1.5 cm outside only with 2 cm padding.
  for (const auto& l : robot->links) {
    if (l.shapes.empty() || l.shapes[0].kind != LinkShape::Kind::Mesh) continue;
    RobotModel one;
    one.links.push_back(l);
    auto cloud = sample_robot(one, 2000, 5);
    const InflatedShape bare(l.shapes[0], l.pose * l.shapes[0].origin, 0.0, 1.0);
    const InflatedShape padded(l.shapes[0], l.pose * l.shapes[0].origin, 0.02, 1.0);
    std::size_t inner = 0, outer_padded = 0;
    for (std::size_t i = 0; i < cloud->size(); ++i) {
      const Eigen::Vector3d p = cloud->points[i].cast<double>(), n = cloud->normals[i].cast<double>();
      inner += bare.contains(p - 0.002 * n);
      outer_padded += padded.contains(p + 0.015 * n);
    }
    EXPECT_GE(inner, cloud->size() * 98 / 100) << l.name;
    EXPECT_EQ(outer_padded, cloud->size()) << l.name;
  }
}

TEST(SelfFilter, RegisteredRobotLeavesNoPointBehind) {
  for (const auto& s : scenarios()) {
    const auto robot = pose_robot(load_urdf(s.urdf, Geometry::Collision, example_packages()), s.joints);
    const auto model = sample_robot(*robot, 20000, 1);
    CellOptions co;
    co.base_in_map = s.base_in_map;
    const Cell cell = make_cell(*robot, co);
    std::mt19937_64 rng(5);
    RegistrationOptions ro;
    ro.threads = 2;
    const auto reg = register_robot(cell.map, *model, perturbed_seed(s.base_in_map, rng, 0.2, 0.3), ro);
    ASSERT_TRUE(reg.ok) << reg.failure;
    std::size_t robot_pts = std::count(cell.is_robot.begin(), cell.is_robot.end(), 1);
    for (const bool shapes : {false, true}) {
      const auto node = make_node<SelfFilterNode>(shapes ? std::map<std::string, ParamValue>{{"method", std::string("shapes")},
                                                                                      {"padding", 0.02}}
                                                  : std::map<std::string, ParamValue>{{"distance", 0.02}});
      TestContext ctx;
      auto map = std::make_shared<PointCloud>(cell.map);
      auto t = std::make_shared<RigidTransform>();
      t->transform = reg.base_from_map;
      t->source_frame = "map";
      t->target_frame = robot->base_frame;
      ctx.set(SelfFilterNode::kCloud, map);
      ctx.set(SelfFilterNode::kTransform, t);
      ctx.set(SelfFilterNode::kRobot, robot);
      ctx.set(SelfFilterNode::kRobotCloud, model);
      node->run(ctx);
      const auto keep = shapes ? keep_outside_shapes(cell.map, *robot, reg.base_from_map, 0.02, 1.0, 2)
                               : keep_far_from_cloud(cell.map, *model, reg.base_from_map, 0.02, 2);
      std::size_t robot_left = 0, other_removed = 0;
      for (std::size_t i = 0; i < keep.size(); ++i) {
        robot_left += keep[i] && cell.is_robot[i];
        other_removed += !keep[i] && !cell.is_robot[i];
      }
      EXPECT_EQ(robot_left, 0u) << s.name << (shapes ? " shapes" : " distance");
      // Only the table right around the base (within the padding) may go with the robot.
      EXPECT_LT(other_removed, robot_pts / 4) << s.name;
      EXPECT_EQ(ctx.real_metric("points_removed"), static_cast<double>(robot_pts + other_removed));
      EXPECT_EQ(ctx.out(SelfFilterNode::kCloudOut)->size() + ctx.out(SelfFilterNode::kRemoved)->size(), cell.map.size());
      std::printf("%s %s: %zu robot points all removed, %zu other points removed with them\n", s.name.c_str(),
                  shapes ? "shapes" : "distance", robot_pts, other_removed);
    }
  }
}

}  // namespace
}  // namespace cellmap::robot::test
