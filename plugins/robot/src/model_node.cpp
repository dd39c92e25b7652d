#include "model_node.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "sampling.hpp"

namespace cellmap::robot {

NodeSpec ModelNode::spec() {
  return NodeSpec("robot.model", "Load a URDF with its meshes, pose it at given joint positions, sample its surface")
      .describe(
          "Reads the URDF with urdfdom and every mesh it references with assimp (STL binary/ASCII, COLLADA, OBJ, "
          "glTF turned from its y-up to the link's z-up; mesh scale honoured; box, cylinder and sphere "
          "primitives). Mesh URIs: package://NAME/... through `packages`, then ROS_PACKAGE_PATH; file://; paths "
          "relative to the URDF. Forward kinematics at "
          "`joints`; mimic joints follow their leader. The cloud is the robot surface sampled at `density` "
          "points per m2 (area-weighted, repeatable by `seed`) with outward normals, in the base frame, from "
          "the `surface` geometry; the robot output holds the `geometry` one.")
      .output(kRobot, "the posed robot: every link's pose and shapes in the base frame")
      .output(kCloud, "the robot's surface, sampled, with normals, in the base frame");
}

void ModelNode::params(ParamBinder& b) {
  b.input_path("urdf", urdf_).describe("the URDF file (already expanded, no xacro)");
  b.string_map("packages", lookup_.packages)
      .describe("ROS package name -> folder for package:// URIs; relative folders are relative to "
                "the graph file's folder");
  b.boolean("use_ros_package_path", lookup_.use_ros_package_path, true)
      .describe("look up packages missing from `packages` on ROS_PACKAGE_PATH");
  b.choice("geometry", geometry_, "collision", {{"collision", Geometry::Collision}, {"visual", Geometry::Visual}})
      .describe("the link geometry of the robot output: the volume kept free in the workspace. The foot under "
                "which registration looks for the support is found on the `surface` geometry");
  b.choice("surface", surface_, "visual", {{"visual", Geometry::Surface}, {"collision", Geometry::Collision}})
      .describe("the link geometry sampled into the cloud that registration fits to the map: visual is the "
                "surface a depth sensor sees (a link without visual geometry, or whose visual mesh does not "
                "load, gives its collision geometry, said in the log); collision meshes are often hulls grown "
                "past the robot, which moved the fit by up to 15 mm on the corpus's KR 16. The base's underside "
                "(the robot output's foot, metric `foot`) is found on it too");
  b.real_map("joints", joints_)
                 .with_unit("rad or m")
      .describe("joint name -> position; unlisted joints sit at 0 clamped into their limits; "
                "values are checked against the URDF limits");
  b.string("base_frame", base_frame_, "")
      .describe("link whose frame the outputs are in (the robot's base); empty: the URDF's root link, or, when "
                "the root has no geometry and holds one child by one fixed joint (a world link, a mount), "
                "that child");
  b.real("density", density_, 20000).range(1, 1e7).with_unit("points/m2")
      .describe("surface sampling density of the cloud");
  b.integer("seed", seed_, 1).at_least(0).describe("random seed of the sampling");
}

void ModelNode::run(Context& ctx) {
  // The surface is loaded beside the geometry only when it differs, through the same parse and mesh cache.
  const auto descs = surface_ == geometry_ ? load_urdf(urdf_, std::vector<Geometry>{geometry_}, lookup_)
                                           : load_urdf(urdf_, {geometry_, surface_}, lookup_);
  const RobotDescription& desc = descs.front();
  ctx.progress(0.6);
  std::string why;
  const std::string base = base_frame_.empty() ? default_base(desc, &why) : base_frame_;
  if (!base_frame_.empty()) why = "set by base_frame";
  ctx.log().info("robot.model: base frame '{}' ({})", base, why);
  auto model = pose_robot(desc, joints_, base);
  std::shared_ptr<RobotModel> surface = model;
  if (descs.size() > 1) {
    const RobotDescription& seen = descs.back();
    for (const auto& why_not : seen.surface_fallbacks)
      ctx.log().warn("robot.model: the surface samples the collision geometry of {}", why_not);
    ctx.metric("surface_fallbacks", static_cast<std::int64_t>(seen.surface_fallbacks.size()));
    surface = pose_robot(seen, joints_, base);
    // The foot from what a sensor sees: collision shapes are grown past the robot, and a sphere's bottom lies
    // below the face the robot stands on (Drake's UR3e: 58 mm).
    model->foot = foot_point(*surface);
    for (auto& link : model->links)
      for (const auto& seen_link : surface->links)
        if (seen_link.name == link.name) link.surface = seen_link.shapes;
  }
  SampleStats stats;
  auto cloud = sample_robot(*surface, density_, seed_, &stats);
  // Refused here, with the URDF's name: downstream an empty robot cloud is only "cloud is empty" at the fit.
  if (stats.shapes == 0)
    throw Error(fmt::format("{}: no link has visual or collision geometry: the robot has no surface to be found "
                            "by in the map and no volume to keep free",
                            urdf_.string()));
  if (cloud->empty())
    throw Error(fmt::format("{}: its {:.4f} m2 of surface gave no point at density {} points/m2: raise density",
                            urdf_.string(), stats.area, density_));
  ctx.metric("links", static_cast<std::int64_t>(model->links.size()));
  ctx.metric("movable_joints", static_cast<std::int64_t>(model->joints.size()));
  ctx.metric("shapes", static_cast<std::int64_t>(stats.shapes));
  ctx.metric("triangles", static_cast<std::int64_t>(stats.triangles));
  ctx.metric("area", stats.area);
  ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
  if (const auto foot = foot_point(*model)) ctx.metric("foot", *foot);
  ctx.output(kRobot, std::move(model));
  ctx.output(kCloud, std::move(cloud));
}

}  // namespace cellmap::robot
