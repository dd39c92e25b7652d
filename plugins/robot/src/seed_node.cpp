#include "seed_node.hpp"

#include <cmath>

#include "cellmap/kit/pose_yaml.hpp"

namespace cellmap::robot {

NodeSpec SeedNode::spec() {
  return NodeSpec("robot.seed", "The seed hologram's pose: a rough robot-base pose in the map")
      .describe(
          "Either a file the headset exported (YAML or JSON: `matrix` 4x4, or `position` + `orientation` "
          "quaternion x y z w), or `xyz` with `rpy` or `quaternion`. The output maps base-frame points into the "
          "map: p_map = transform * p_base (source_frame = the robot's base frame, target_frame = map_frame). "
          "The base frame's name is the wired robot's (robot.model), or `base_frame` without one.")
      .input(kRobot, "the robot (robot.model): the seed is the pose of its base frame")
      .output(kTransform, "base -> map: the seed pose of the robot's base in the map")
;
}

void SeedNode::params(ParamBinder& b) {
  const auto no_file = [this] { return file_.empty(); };
  const char* with_file = "cannot be set together with file";
  b.input_path("file", file_).make_optional().role(Role::SeedFile)
      .describe("pose file; when set, xyz/rpy/quaternion must not be");
  b.vector("xyz", xyz_, {0, 0, 0}, 3).with_unit("m").describe("position of the base in the map")
      .when(no_file, with_file);
  b.vector("rpy", [this](const std::vector<double>& r) { pose_ = kit::pose_from_rpy(xyz_, r); }, {0, 0, 0}, 3).with_unit("rad")
      .describe("roll pitch yaw (fixed axes X, Y, Z, as URDF)")
      .when(no_file, with_file)
      .when([this] { return !quaternion_set_; }, "cannot be set together with quaternion");
  b.vector("quaternion", [this](const std::vector<double>& q) { pose_ = kit::pose_from_quaternion(xyz_, q, "quaternion"); }, {0, 0, 0, 1}, 4)
      .describe("orientation as qx qy qz qw; exclusive with rpy; must be unit")
      .mark_set(quaternion_set_)
      .when(no_file, with_file)
      .when([this] { return quaternion_set_; });
  b.string("base_frame", base_frame_, "").make_optional()
      .describe("name of the robot base frame, when no robot is wired (with one, it must be the robot's)");
  b.string("map_frame", map_frame_, "map").describe("name of the map frame");
}

std::string SeedNode::base_frame(const RobotModel* robot) const {
  if (robot && base_frame_ && *base_frame_ != robot->base_frame)
    throw Error("robot.seed: base_frame '" + *base_frame_ + "' is not the wired robot's base frame '" +
                robot->base_frame + "'");
  if (robot) return robot->base_frame;
  if (base_frame_) return *base_frame_;
  throw Error("robot.seed: wire 'robot' (robot.model) or set base_frame: the seed is the pose of the robot's base "
              "frame, which it names");
}

void SeedNode::run(Context& ctx) {
  auto out = std::make_shared<RigidTransform>();
  out->transform = file_.empty() ? pose_ : kit::read_pose_file(file_);
  out->source_frame = base_frame(ctx.input(kRobot).get());
  out->target_frame = map_frame_;
  const Eigen::Vector3d t = out->transform.translation();
  ctx.metric("x", t.x());
  ctx.metric("y", t.y());
  ctx.metric("z", t.z());
  const Eigen::Vector3d fwd = out->transform.linear().col(0);
  ctx.metric("yaw_deg", std::atan2(fwd.y(), fwd.x()) * 180.0 / M_PI);
  ctx.output(kTransform, std::move(out));
}

}  // namespace cellmap::robot
