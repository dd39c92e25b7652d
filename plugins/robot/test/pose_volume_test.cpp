#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <fstream>

#include "cellmap/types/occupancy.hpp"
#include "clear_self_node.hpp"
#include "cellmap/kit/base_frame.hpp"
#include "cellmap/kit/pose_yaml.hpp"
#include "pose_writer.hpp"
#include "cellmap/kit/robot_volume.hpp"
#include "synthetic_cell.hpp"
#include "cellmap/testing.hpp"

namespace cellmap::robot::test {
namespace {
using cellmap::testing::make_node;
using cellmap::testing::TestContext;
using kit::pose_from_quaternion;
using kit::pose_from_rpy;
using kit::read_pose_file;
using kit::robot_voxels;
namespace fs = std::filesystem;

Eigen::Isometry3d some_pose() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = (Eigen::AngleAxisd(1.2, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.69, 1.54, 0.75);
  return t;
}

TEST(WritePose, YamlAndJsonReadBackAsTheSameSeedPose) {
  PoseRecord rec;
  rec.base_in_map = some_pose();
  rec.map_frame = "map";
  rec.base_frame = "panda_link0";
  rec.quality = {{"fitness", 0.5}, {"doubtful", std::int64_t(0)}, {"covariance", std::vector<double>(36, 1e-6)}};
  for (const auto& [name, text] : {std::pair{"p.yaml", pose_yaml(rec)}, std::pair{"p.json", pose_json(rec)}}) {
    const fs::path p = fs::temp_directory_path() / ("cellmap_write_pose_" + std::to_string(::getpid()) + name);
    std::ofstream(p) << text;
    const Eigen::Isometry3d back = read_pose_file(p);  // robot.seed's reader: `pose:` then its matrix
    EXPECT_LT((back.matrix() - rec.base_in_map.matrix()).cwiseAbs().maxCoeff(), 1e-8) << name;
    EXPECT_EQ(kit::pose_file_base_frame(p), "panda_link0") << name;  // what io.read_octomap's `pose` reads
    fs::remove(p);
  }
  // URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Vector3d rpy = urdf_rpy(rec.base_in_map.linear());
  EXPECT_NEAR(rpy.x(), -0.2, 1e-12);
  EXPECT_NEAR(rpy.y(), 0.1, 1e-12);
  EXPECT_NEAR(rpy.z(), 1.2, 1e-12);
  const std::string y = pose_yaml(rec);
  EXPECT_NE(y.find("urdf_origin: \"<origin xyz=\\\"0.69 1.54 0.75\\\" rpy=\\\"-0.2 0.1 1.2\\\"/>\""), std::string::npos) << y;
  EXPECT_NE(y.find("map_to_base:"), std::string::npos);
  EXPECT_NE(y.find("  fitness: 0.5"), std::string::npos);
}

// A 10 cm cube robot at the origin and a 2 cm map: occupied voxels inside it, touching it, and clear of it.
RobotLink cube_link(const std::string& name, double z_centre, bool on_base) {
  RobotLink l;
  l.name = name;
  l.on_base = on_base;
  LinkShape s;
  s.kind = LinkShape::Kind::Box;
  s.size = Eigen::Vector3d(0.1, 0.1, 0.1);
  s.origin.translation() = Eigen::Vector3d(0, 0, z_centre);
  l.shapes.push_back(s);
  return l;
}

std::shared_ptr<RobotModel> cube_robot() {
  auto r = std::make_shared<RobotModel>();
  r->base_frame = "base_link";
  r->links.push_back(cube_link("base_link", 0.05, true));
  return r;
}

// robot.clear_self on `tree` with `params`: the tree it writes and its metrics.
std::pair<std::shared_ptr<const octomap::OcTree>, std::map<std::string, MetricValue>> clear_self(
    const std::shared_ptr<octomap::OcTree>& tree, const std::shared_ptr<RobotModel>& robot,
    const std::map<std::string, ParamValue>& params, std::shared_ptr<VoxelEditSet> edits = nullptr,
    std::shared_ptr<octomap::OcTree> sensed = nullptr) {
  TestContext ctx;
  auto map = std::make_shared<OccupancyMap>();
  map->tree = tree;
  map->frame = robot->base_frame;
  ctx.set(ClearSelfNode::kOccupancy, map);
  ctx.set(ClearSelfNode::kRobot, robot);
  if (edits) ctx.set(ClearSelfNode::kEdits, edits);
  if (sensed) {
    auto before = std::make_shared<OccupancyMap>();
    before->tree = sensed;
    before->frame = robot->base_frame;
    ctx.set(ClearSelfNode::kSensed, before);
  }
  make_node<ClearSelfNode>(params)->run(ctx);
  const auto out = ctx.out(ClearSelfNode::kOccupancyOut);
  EXPECT_TRUE(out && out->tree);
  return {out ? out->tree : nullptr, ctx.metrics};
}

bool occupied(const octomap::OcTree& t, double x, double y, double z) {
  const auto* n = t.search(x, y, z);
  return n && t.isNodeOccupied(n);
}

TEST(ClearSelf, FreesEveryVoxelMeetingTheGrownRobotAndNoFarOne) {
  auto tree = std::make_shared<octomap::OcTree>(0.02);
  // A table top under the robot (z in [-0.02, 0]) and a wall of voxels 0 .. 0.2 m away along x.
  for (double x = -0.3; x <= 0.3; x += 0.02)
    for (double y = -0.3; y <= 0.3; y += 0.02) tree->updateNode(octomap::point3d(x + 0.01, y + 0.01, -0.01), true);
  for (double x = 0.0; x <= 0.2; x += 0.02) tree->updateNode(octomap::point3d(x + 0.01, 0.01, 0.05), true);
  const auto robot = cube_robot();
  // Unpadded, a voxel meets the closed cube when it touches it: the 6 x 6 table voxels under its 10 cm
  // footprint (their top faces are its underside) and the wall voxels at x 0.01, 0.03, 0.05 (its face at 0.05).
  const auto inside0 = robot_voxels(*tree, *robot, 0.0, 5).meeting;
  EXPECT_EQ(inside0.size(), 39u);

  const auto [out, metrics] = clear_self(tree, robot, {{"self_padding", 0.03}});
  ASSERT_TRUE(out);
  EXPECT_EQ(robot_voxels(*out, *robot, 0.03, 8).meeting.size(), 0u);
  EXPECT_GT(std::get<std::int64_t>(metrics.at("voxels_cleared")), 0);
  // Far voxels stay: a table voxel 0.2 m from the cube and the wall's end.
  EXPECT_TRUE(occupied(*out, 0.25, 0.25, -0.01));
  EXPECT_TRUE(occupied(*out, 0.19, 0.01, 0.05));
  // The table right under the robot met the padded base and was freed.
  EXPECT_FALSE(occupied(*out, 0.01, 0.01, -0.01));
}

// The cube base and an arm link 10 cm square, 0.3-0.4 m up, in a 2 cm map: a floor slab, a tool blob 4-12 cm off
// the arm's +x face, a column from the floor up to the arm's -x face, a blob beside the base, a bar 0.6 m long
// off the arm's +y face.
TEST(ClearSelf, FreesWhatTouchesTheArmAndNothingElse) {
  auto robot = cube_robot();
  robot->links.push_back(cube_link("forearm", 0.35, false));
  auto tree = std::make_shared<octomap::OcTree>(0.02);
  auto fill = [&](Eigen::Vector3d lo, Eigen::Vector3d hi) {
    for (double x = lo.x(); x < hi.x() - 1e-9; x += 0.02)
      for (double y = lo.y(); y < hi.y() - 1e-9; y += 0.02)
        for (double z = lo.z(); z < hi.z() - 1e-9; z += 0.02)
          tree->updateNode(octomap::point3d(x + 0.01, y + 0.01, z + 0.01), true);
  };
  fill({-0.4, -0.4, -0.04}, {0.4, 0.4, 0.0});     // floor
  fill({0.06, -0.04, 0.32}, {0.14, 0.04, 0.38});  // tool: 4 x 4 x 3 voxels, the first layer within the padding
  fill({-0.14, -0.02, 0.0}, {-0.06, 0.02, 0.36}); // column on the floor
  fill({0.06, 0.06, 0.04}, {0.12, 0.12, 0.08});   // beside the base
  fill({-0.3, 0.06, 0.36}, {0.3, 0.1, 0.38});     // bar
  const auto [freed, m] = clear_self(tree, robot, {{"attached", std::string("free")}});
  // One part: the tool, less its layer within 2 cm of the arm (3 x 4 x 3 voxels).
  EXPECT_EQ(std::get<std::int64_t>(m.at("attached_parts")), 1);
  EXPECT_EQ(std::get<std::int64_t>(m.at("attached_voxels")), 36);
  EXPECT_FALSE(occupied(*freed, 0.11, 0.01, 0.35));
  EXPECT_TRUE(occupied(*freed, -0.11, 0.01, 0.2));   // the column stands on the floor
  EXPECT_TRUE(occupied(*freed, 0.09, 0.09, 0.05));   // beside the base
  EXPECT_TRUE(occupied(*freed, 0.25, 0.07, 0.37));   // the bar is longer than attached_extent
  // A map cropped 0.4 m about the base: the tool's far corner (0.39 m out) lies within a voxel and a half of the
  // crop, so it may be the end of something the crop cut; at 0.45 m it is the tool.
  EXPECT_TRUE(occupied(*clear_self(tree, robot, {{"reach", 0.4}}).first, 0.11, 0.01, 0.35));
  EXPECT_FALSE(occupied(*clear_self(tree, robot, {{"reach", 0.45}}).first, 0.11, 0.01, 0.35));
  // What the user added by hand stays: no sensor saw its support either.
  auto edits = std::make_shared<VoxelEditSet>();
  edits->edits.push_back({VoxelEdit::Op::Add, Eigen::Vector3d(0.13, 0.0, 0.35), {}, "edits.yaml:2"});
  EXPECT_TRUE(occupied(*clear_self(tree, robot, {}, edits).first, 0.11, 0.01, 0.35));
  // A fill_box the user drew over the tool holds it too.
  auto boxes = std::make_shared<VoxelEditSet>();
  boxes->edits.push_back(
      {VoxelEdit::Op::FillBox, Eigen::Vector3d(0.1, -0.02, 0.33), Eigen::Vector3d(0.12, 0.02, 0.37), "edits.yaml:3"});
  EXPECT_TRUE(occupied(*clear_self(tree, robot, {}, boxes).first, 0.11, 0.01, 0.35));
  // The sensors saw a strut from the tool down to the floor, which a clear_box or a zone took out: the tool is the
  // end of something, and stays.
  auto sensed = std::make_shared<octomap::OcTree>(*tree);
  for (double z = 0.01; z < 0.32; z += 0.02) sensed->updateNode(octomap::point3d(0.13, 0.01, z), true);
  EXPECT_TRUE(occupied(*clear_self(tree, robot, {}, nullptr, sensed).first, 0.11, 0.01, 0.35));
  const auto unchanged = std::make_shared<octomap::OcTree>(*tree);
  EXPECT_FALSE(occupied(*clear_self(tree, robot, {}, nullptr, unchanged).first, 0.11, 0.01, 0.35));
  // A blob bridging the arm and the base is the base's neighbour.
  auto bridged = std::make_shared<octomap::OcTree>(*tree);
  for (double z = 0.11; z < 0.3; z += 0.02) bridged->updateNode(octomap::point3d(-0.07, 0.07, z), true);
  const auto [kept_bridge, bm] = clear_self(bridged, robot, {});
  EXPECT_FALSE(occupied(*kept_bridge, -0.07, 0.07, 0.29));  // its top met the arm: freed with it
  EXPECT_TRUE(occupied(*kept_bridge, -0.07, 0.07, 0.21));
  EXPECT_EQ(std::get<std::int64_t>(bm.at("attached_parts")), 1);  // the tool alone
  edits->frame = "world";
  try {
    clear_self(tree, robot, {}, edits);
    ADD_FAILURE() << "edits in another frame than the map's were taken";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "robot.clear_self: the voxel edits are in frame 'world', the map in 'base_link'");
  }
  const auto [kept, k] = clear_self(tree, robot, {{"attached", std::string("keep")}});
  EXPECT_EQ(std::get<std::int64_t>(k.at("attached_voxels")), 36);
  EXPECT_TRUE(occupied(*kept, 0.11, 0.01, 0.35));
}

}  // namespace
}  // namespace cellmap::robot::test
