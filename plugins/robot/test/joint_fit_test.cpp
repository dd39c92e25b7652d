// The joint check on a robot whose answer is known: example-robot-data's UR5 mapped by the synthetic headset at
// one set of joint values, and its model posed at those values or at a shoulder 1.15 deg off them.
#include <gtest/gtest.h>

#include <cmath>

#include "joint_fit.hpp"
#include "synthetic_cell.hpp"

namespace cellmap::robot::test {
namespace {

constexpr double kDeg = M_PI / 180.0;

const std::map<std::string, double> kJoints = {
    {"shoulder_lift_joint", -1.0}, {"elbow_joint", 1.2}, {"wrist_1_joint", -0.6}, {"wrist_2_joint", 0.8}};

struct Mapped {
  RobotDescription desc;
  Cell cell;
};

const Mapped& mapped() {
  static const Mapped m = [] {
    Mapped out{load_urdf(ur5_urdf(), Geometry::Visual, example_packages()), {}};
    CellOptions co;
    co.base_in_map.translation() = Eigen::Vector3d(0.4, -0.2, 0.75);
    co.base_in_map.linear() = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    co.occluder = false;
    // Three standpoints around it, as a walk has.
    const auto robot = pose_robot(out.desc, kJoints);
    for (const Eigen::Vector3d eye : {Eigen::Vector3d(2.2, -1.6, 1.7), Eigen::Vector3d(-1.8, 1.9, 1.6),
                                      Eigen::Vector3d(0.3, 2.4, 1.5)}) {
      co.eye = eye;
      ++co.seed;
      const Cell view = make_cell(*robot, co);
      out.cell.base_in_map = view.base_in_map;
      out.cell.map.points.insert(out.cell.map.points.end(), view.map.points.begin(), view.map.points.end());
    }
    return out;
  }();
  return m;
}

// The robot stands on the table: its tilt and height are the fit's.
JointFitOptions on_table() {
  JointFitOptions o;
  o.hold_tilt = true;
  return o;
}

const JointOffset& find(const std::vector<JointOffset>& offsets, const std::string& joint) {
  for (const auto& o : offsets)
    if (o.joint == joint) return o;
  throw std::runtime_error("no offset for " + joint);
}

TEST(JointFit, TheValuesTheRobotStoodAtShowNoOffset) {
  const auto& m = mapped();
  const auto offsets = joint_offsets(*pose_robot(m.desc, kJoints), m.cell.map, m.cell.base_in_map.inverse(), on_table());
  ASSERT_GE(offsets.size(), 3u);
  for (const auto& o : offsets) {
    SCOPED_TRACE(o.joint + " sigma " + std::to_string(o.sigma) + " pairs " + std::to_string(o.pairs));
    EXPECT_FALSE(o.prismatic);
    EXPECT_GT(o.pairs, 300u);
    // Within its sigma; a joint the map pins (the shoulder: long links seen from three sides) also
    // within a tenth of the 1.15 deg the next test reads.
    EXPECT_LT(std::abs(o.offset), 3 * o.sigma);
    if (o.sigma < 0.1 * kDeg) EXPECT_LT(std::abs(o.offset), 0.12 * kDeg);
  }
}

TEST(JointFit, AShoulderOffItsValueIsReadOffTheMap) {
  const auto& m = mapped();
  auto told = kJoints;
  told["shoulder_lift_joint"] -= 0.02;  // the map shows it 0.02 rad (1.15 deg) further on
  const auto offsets = joint_offsets(*pose_robot(m.desc, told), m.cell.map, m.cell.base_in_map.inverse(), on_table());
  const JointOffset& shoulder = find(offsets, "shoulder_lift_joint");
  SCOPED_TRACE("sigma " + std::to_string(shoulder.sigma));
  EXPECT_NEAR(shoulder.offset, 0.02, 0.2 * kDeg);
  EXPECT_GT(std::abs(shoulder.offset), 4 * shoulder.sigma);
  // The joints beyond it are where they were told to be relative to it.
  const JointOffset& elbow = find(offsets, "elbow_joint");
  EXPECT_LT(std::abs(elbow.offset), 0.3 * kDeg);
  EXPECT_LT(elbow.sigma, 0.15 * kDeg);
}

TEST(JointFit, NoMapNearTheRobotReadsNothing) {
  const auto& m = mapped();
  PointCloud far;
  far.points.push_back(Eigen::Vector3f(50, 50, 50));
  EXPECT_TRUE(joint_offsets(*pose_robot(m.desc, kJoints), far, m.cell.base_in_map.inverse(), {}).empty());
  EXPECT_TRUE(joint_offsets(*pose_robot(m.desc, kJoints), PointCloud{}, m.cell.base_in_map.inverse(), {}).empty());
}

}  // namespace
}  // namespace cellmap::robot::test
