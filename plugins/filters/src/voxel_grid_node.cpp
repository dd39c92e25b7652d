#include "voxel_grid_node.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

NodeSpec VoxelGridNode::spec() {
  return NodeSpec("filter.voxel_grid", "Voxel-grid downsampling: one point per occupied cubic voxel")
      .describe("Voxels are PCL VoxelGrid's (floor(p/leaf) per axis from the cloud's minimum) and so is the output "
                "order. The index is 64-bit, so a huge extent with a tiny leaf is downsampled correctly instead of "
                "being passed through as PCL does.")
      .input(kCloud, "points to downsample")
      .output(kCloudOut, "one point per voxel");
}

void VoxelGridNode::params(ParamBinder& b) {
  b.real("leaf", options_.leaf, 0.01).range(1e-6, 100).with_unit("m").describe("edge of a cubic voxel");
  b.choice("representative", options_.nearest, "centroid", {{"centroid", false}, {"nearest", true}})
      .describe("centroid: the mean of the voxel's points; nearest: the input point nearest that mean");
  b.integer("min_points", options_.min_points, 1).range(1, 1e9).describe("voxels with fewer points give no output");
  nan_param(b, nan_);
}

void VoxelGridNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto o = options_;
  o.threads = ctx.threads();
  VoxelGridStats stats;
  Phases phases;
  auto out = std::make_shared<PointCloud>(voxel_grid(*in, o, &stats, &phases));
  phases.report(ctx);
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("voxels", static_cast<std::int64_t>(stats.voxels));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.metric("leaf", options_.leaf);
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace cellmap::filters
