#include <octomap/OcTree.h>

#include "build.hpp"
#include "build_node.hpp"
#include "publish_map.hpp"

namespace cellmap::occupancy {

NodeSpec BuildNode::spec() {
  return NodeSpec("occupancy.build", "An OctoMap of a cloud (marking) or of scans with sensor origins (ray casting)")
      .input(kCloud, "mode mark: points in the robot base frame, downsampled at `leaf`")
      .input(kScans, "mode raycast: scans with their sensor origins, in the base frame")
      .output(kOccupancy, "the map; finest voxel size `leaf`")
      .describe("The map MoveIt gets: build it in the robot's base frame (the map takes the input's frame), after "
                "filter.transform, filter.crop, "
                "filter.voxel_grid and robot.self_filter. Reports occupied and free cells (finest voxels), "
                "leaves and, for raycast, unique endpoints.")
      .metric_role(Role::FreeSpace, "free");
}

void BuildNode::params(ParamBinder& b) {
  const auto raycast = [this] { return raycast_; };
  b.choice("mode", raycast_, "mark", {{"mark", false}, {"raycast", true}})
      .describe("mark: every voxel holding a point is occupied, all else unknown. raycast: free "
                "space carved from each sensor origin, as OctoMap's insertPointCloud(discretize) does");
  b.real("leaf", leaf_, 0.05).range(0.001, 10).with_unit("m").describe("voxel size D_leaf");
  b.real("prob_hit", model_.prob_hit, 0.7).range(0.5, 1.0).describe("occupancy probability of a hit");
  b.real("prob_miss", model_.prob_miss, 0.4).range(0.0, 0.5).describe("raycast: probability of a miss").when(raycast);
  b.real("clamp_min", model_.clamp_min, 0.1192).range(0.0, 0.5).describe("lower clamping probability")
      .check([this] { return model_.clamp_min < model_.clamp_max; }, "clamp_min must be below clamp_max");
  b.real("clamp_max", model_.clamp_max, 0.971).range(0.5, 1.0).describe("upper clamping probability");
  b.real("max_range", max_range_, -1.0).at_least(-1.0).with_unit("m")
      .describe("raycast: rays longer than this are cut and carve free space only; -1: unlimited")
      .when(raycast)
      .check([this] { return max_range_ >= 0 || max_range_ == -1.0; }, "max_range must be -1 or >= 0");
  b.real("keep_radius", keep_radius_, 0).at_least(0).with_unit("m")
      .describe("drop every voxel whose centre is farther than this from the frame's origin, after "
                "building: the robot's reach for a ray-cast map, whose rays start far away; 0: keep all");
  b.real("base_snap", base_snap_, 0).range(0, 0.02).with_unit("m").when([this] { return !raycast_; }, "is read only with mode mark")
      .describe("mark: points up to this far above the frame's xy plane (z = 0: in the robot's base frame, the surface "
                "it stands on) are marked in the voxels below it, where that surface's material is. The plane is a "
                "face of the voxels by construction, so without it a millimetre of the floor's height or tilt "
                "decides, patch by patch, whether the floor also fills the voxel layer above; 0: every point where "
                "it lies");
  b.string("frame", frame_, "").make_optional()
      .describe("the frame the input must be in (the robot base); unset: the map is in the input's frame");
}

void BuildNode::run(Context& ctx) {
  auto cloud = ctx.input(kCloud);
  auto scans = ctx.input(kScans);
  std::shared_ptr<octomap::OcTree> tree;
  if (!raycast_) {
    if (!cloud) throw Error("occupancy.build: mode 'mark' needs the 'cloud' input");
    if (scans) throw Error("occupancy.build: mode 'mark' takes 'cloud' only; wire 'scans' with mode 'raycast'");
    if (frame_ && cloud->frame != *frame_)
      throw Error("occupancy.build: cloud is in frame '" + cloud->frame + "', expected '" + *frame_ +
                  "' (transform it first)");
    MarkStats st;
    if (base_snap_ > 0) {
      std::vector<Eigen::Vector3f> points = cloud->points;
      std::int64_t snapped = 0;
      // Below the face by a hundredth of a voxel: into the voxel under it, whatever the float rounding.
      const float below = static_cast<float>(-leaf_ / 100), snap = static_cast<float>(base_snap_);
      for (auto& p : points)
        if (p.z() >= 0 && p.z() < snap) p.z() = below, ++snapped;
      tree = mark_points(points, leaf_, model_, ctx.threads(), kCloud.name(), &st);
      ctx.metric("base_snapped", snapped);
    } else {
      tree = mark_points(cloud->points, leaf_, model_, ctx.threads(), kCloud.name(), &st);
    }
    ctx.metric("points", std::int64_t(st.points));
  } else {
    if (!scans) throw Error("occupancy.build: mode 'raycast' needs the 'scans' input");
    if (cloud) throw Error("occupancy.build: mode 'raycast' takes 'scans' only; wire 'cloud' with mode 'mark'");
    if (frame_ && scans->frame != *frame_)
      throw Error("occupancy.build: scans are in frame '" + scans->frame + "', expected '" + *frame_ + "'");
    std::vector<RayScan> rs;
    for (std::size_t i = 0; i < scans->scans.size(); ++i)
      rs.push_back({scans->scans[i].origin.cast<float>(), scans->points_of(i)});
    RaycastStats st;
    tree = raycast_scans(rs, leaf_, model_, max_range_, ctx.threads(), kScans.name(), &st,
                         [&](double f) { ctx.progress(f); });
    ctx.metric("points", std::int64_t(st.points));
    ctx.metric("endpoints", std::int64_t(st.endpoints));
  }
  ctx.metric("leaf", leaf_);
  if (keep_radius_ > 0) ctx.metric("cropped_cells", static_cast<std::int64_t>(crop_to_sphere(*tree, keep_radius_)));
  publish_map(ctx, kOccupancy, std::move(tree), cloud ? cloud->frame : scans->frame);
}

}  // namespace cellmap::occupancy
