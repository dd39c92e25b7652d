#include "seed_node.hpp"

#include <cmath>

#include "cellmap/kit/pose_yaml.hpp"

namespace cellmap::robot {

NodeSpec SeedNode::spec() {
  return NodeSpec("robot.seed", "The seed hologram's pose: a rough robot-base pose in the map")
      .describe(
          "Either a file the headset exported (YAML or JSON: `matrix` 4x4, or `position` + `orientation` "
          "quaternion x y z w), or `xyz` with `rpy` or `quaternion`. The output maps base-frame points into the "
          "map: p_map = transform * p_base (source_frame = base_frame, target_frame = map_frame).")
      .output<RigidTransform>("transform", "base -> map: the seed pose of the robot's base in the map")
      .param(ParamSpec::input_path("file").make_optional()
                 .describe("pose file; when set, xyz/rpy/quaternion must not be"))
      .param(ParamSpec::vector("xyz", {0, 0, 0}, 3).with_unit("m").describe("position of the base in the map"))
      .param(ParamSpec::vector("rpy", {0, 0, 0}, 3).with_unit("rad")
                 .describe("roll pitch yaw (fixed axes X, Y, Z, as URDF)"))
      .param(ParamSpec::vector("quaternion", {0, 0, 0, 1}, 4)
                 .describe("orientation as qx qy qz qw; exclusive with rpy; must be unit"))
      .param(ParamSpec::string("base_frame", "base_link").describe("name of the robot base frame"))
      .param(ParamSpec::string("map_frame", "map").describe("name of the map frame"));
}

SeedNode::SeedNode(const Params& p)
    : base_frame_(p.get<std::string>("base_frame")), map_frame_(p.get<std::string>("map_frame")) {
  if (p.has("file")) {
    for (const char* k : {"xyz", "rpy", "quaternion"})
      if (p.has(k)) throw ParamError(k, std::string("set either 'file' or '") + k + "', not both");
    file_ = p.get<std::filesystem::path>("file");
    return;
  }
  const auto xyz = p.get<std::vector<double>>("xyz");
  if (p.has("rpy") && p.has("quaternion")) throw ParamError("quaternion", "set either 'rpy' or 'quaternion'");
  if (p.has("quaternion")) {
    try {
      pose_ = kit::pose_from_quaternion(xyz, p.get<std::vector<double>>("quaternion"), "quaternion");
    } catch (const ParamError&) {
      throw;
    } catch (const Error& e) {
      throw ParamError("quaternion", e.what());
    }
  } else {
    pose_ = kit::pose_from_rpy(xyz, p.get<std::vector<double>>("rpy"));
  }
}

void SeedNode::run(Context& ctx) {
  auto out = std::make_shared<RigidTransform>();
  out->transform = file_.empty() ? pose_ : kit::read_pose_file(file_);
  out->source_frame = base_frame_;
  out->target_frame = map_frame_;
  const Eigen::Vector3d t = out->transform.translation();
  ctx.metric("x", t.x());
  ctx.metric("y", t.y());
  ctx.metric("z", t.z());
  const Eigen::Vector3d fwd = out->transform.linear().col(0);
  ctx.metric("yaw_deg", std::atan2(fwd.y(), fwd.x()) * 180.0 / M_PI);
  ctx.output("transform", std::move(out));
}

}  // namespace cellmap::robot
