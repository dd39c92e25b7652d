#include <gtest/gtest.h>

#include <fstream>

#include "cellmap/kit/pose_yaml.hpp"
#include "seed_node.hpp"
#include "cellmap/testing.hpp"

namespace cellmap::robot::test {
namespace {
using cellmap::testing::make_node;
using cellmap::testing::TestContext;
using kit::pose_from_quaternion;
using kit::pose_from_rpy;
using kit::read_pose_file;
namespace fs = std::filesystem;

fs::path write(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("cellmap_robot_seed_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

const Eigen::Isometry3d kTruth = [] {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(1.5, -0.25, 0.75);
  t.linear() = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}();

TEST(Seed, RpyAndQuaternionAgree) {
  const auto a = pose_from_rpy({1.5, -0.25, 0.75}, {0, 0, 0.5});
  const auto b = pose_from_quaternion({1.5, -0.25, 0.75}, {0, 0, std::sin(0.25), std::cos(0.25)}, "q");
  EXPECT_TRUE(a.isApprox(kTruth, 1e-12));
  EXPECT_TRUE(b.isApprox(kTruth, 1e-12));
  // URDF's rpy: roll about X first, then pitch about Y, then yaw about Z, all fixed axes.
  const auto c = pose_from_rpy({0, 0, 0}, {M_PI / 2, 0, M_PI / 2});
  EXPECT_TRUE((c.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE((c.linear() * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(Seed, ReadsMatrixYamlAndQuaternionJson) {
  const auto yaml = write("m.yaml",
                          "# hologram pose\nmatrix:\n"
                          "  - [0.8775825618903728, -0.479425538604203, 0, 1.5]\n"
                          "  - [0.479425538604203, 0.8775825618903728, 0, -0.25]\n"
                          "  - [0, 0, 1, 0.75]\n  - [0, 0, 0, 1]\n");
  EXPECT_TRUE(read_pose_file(yaml).isApprox(kTruth, 1e-9));
  const auto json = write("q.json", "{\"pose\": {\"position\": {\"x\": 1.5, \"y\": -0.25, \"z\": 0.75},\n"
                                    " \"orientation\": {\"x\": 0, \"y\": 0, \"z\": " + std::to_string(std::sin(0.25)) +
                                    ", \"w\": " + std::to_string(std::cos(0.25)) + "}}}\n");
  EXPECT_TRUE(read_pose_file(json).isApprox(kTruth, 1e-5));
  const auto flat = write("flat.json", "[0.8775825618903728, -0.479425538604203, 0, 1.5, 0.479425538604203, "
                                       "0.8775825618903728, 0, -0.25, 0, 0, 1, 0.75, 0, 0, 0, 1]");
  EXPECT_TRUE(read_pose_file(flat).isApprox(kTruth, 1e-9));
  for (const auto& p : {yaml, json, flat}) fs::remove(p);
}

TEST(Seed, NonRigidOrBrokenFilesAreErrors) {
  const auto scaled = write("scaled.yaml", "matrix: [[2, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n");
  auto msg = error_of([&] { read_pose_file(scaled); });
  EXPECT_NE(msg.find(scaled.string() + ":1:9: matrix: not a rigid transform"), std::string::npos) << msg;
  const auto quat = write("q.yaml", "position: [0, 0, 0]\norientation: [0, 0, 0.5, 0.5]\n");
  msg = error_of([&] { read_pose_file(quat); });
  EXPECT_NE(msg.find(quat.string() + ":2:14: orientation"), std::string::npos) << msg;
  EXPECT_NE(msg.find("not unit"), std::string::npos) << msg;
  const auto rows = write("rows.yaml", "matrix:\n  - [1, 0, 0, 0]\n  - [0, 1, 0]\n  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n");
  msg = error_of([&] { read_pose_file(rows); });
  EXPECT_NE(msg.find(rows.string() + ":3:5: matrix row 2: expected 4 values, got 3"), std::string::npos) << msg;
  const auto text = write("nan.json", "{\"position\": [0, \"x\", 0], \"orientation\": [0, 0, 0, 1]}");
  msg = error_of([&] { read_pose_file(text); });
  EXPECT_NE(msg.find("position must be a finite number, got 'x'"), std::string::npos) << msg;
  const auto skew = write("skew.yaml", "matrix: [[1, 0.1, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]\n");
  msg = error_of([&] { read_pose_file(skew); });
  EXPECT_NE(msg.find("not a rigid transform"), std::string::npos) << msg;
  for (const auto& p : {scaled, quat, rows, text, skew}) fs::remove(p);
}

TEST(Seed, NodeFromParamsAndFromFile) {
  {
    const auto node = make_node<SeedNode>(std::map<std::string, ParamValue>{{"xyz", std::vector<double>{1.5, -0.25, 0.75}},
                                    {"rpy", std::vector<double>{0, 0, 0.5}}});
    TestContext ctx;
    auto robot = std::make_shared<RobotModel>();
    robot->base_frame = "panda_link0";
    ctx.set(SeedNode::kRobot, robot);
    node->run(ctx);
    auto t = ctx.out(SeedNode::kTransform);
    ASSERT_TRUE(t);
    EXPECT_TRUE(t->transform.isApprox(kTruth, 1e-12));
    EXPECT_EQ(t->source_frame, "panda_link0");  // the wired robot's base, not a default
    EXPECT_EQ(t->target_frame, "map");
    EXPECT_NEAR(ctx.real_metric("yaw_deg"), 0.5 * 180 / M_PI, 1e-9);
  }
  {
    const auto file = write("node.yaml", "position: [1.5, -0.25, 0.75]\nrotation: {x: 0, y: 0, z: " +
                                             std::to_string(std::sin(0.25)) + ", w: " + std::to_string(std::cos(0.25)) + "}\n");
    const auto node = make_node<SeedNode>(std::map<std::string, ParamValue>{{"file", file.string()},
                                                                             {"base_frame", std::string("mount")}});
    TestContext ctx;
    node->run(ctx);
    EXPECT_TRUE(ctx.out(SeedNode::kTransform)->transform.isApprox(kTruth, 1e-5));
    EXPECT_EQ(ctx.out(SeedNode::kTransform)->source_frame, "mount");
    // A base_frame that is not the wired robot's, and neither of them: one line each, no output.
    auto robot = std::make_shared<RobotModel>();
    robot->base_frame = "panda_link0";
    TestContext wired;
    wired.set(SeedNode::kRobot, robot);
    std::string msg = error_of([&] { node->run(wired); });
    EXPECT_EQ(msg, "robot.seed: base_frame 'mount' is not the wired robot's base frame 'panda_link0'");
    TestContext bare;
    msg = error_of([&] { make_node<SeedNode>("file: " + file.string())->run(bare); });
    EXPECT_EQ(msg, "robot.seed: wire 'robot' (robot.model) or set base_frame: the seed is the pose of the robot's "
                   "base frame, which it names");
    EXPECT_FALSE(bare.out(SeedNode::kTransform));
    fs::remove(file);
  }
  {
    const auto file = write("both.yaml", "matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n");
    EXPECT_THROW(make_node<SeedNode>("file: " + file.string() + "\nrpy: [0, 0, 1]"), ParamError);
    EXPECT_THROW(make_node<SeedNode>("quaternion: [0, 0, 0, 2]"), ParamError);
    fs::remove(file);
  }
}

}  // namespace
}  // namespace cellmap::robot::test
