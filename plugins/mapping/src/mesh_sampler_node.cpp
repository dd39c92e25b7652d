#include <fmt/format.h>

#include "mesh_sampler_node.hpp"

namespace cellmap::mapping {

NodeSpec MeshSamplerNode::spec() {
  return NodeSpec("mapping.mesh_sampler", "Uniform random points on a triangle mesh (area-weighted)")
      .describe(
          "Picks a triangle with probability proportional to its area, then a uniform point in it (barycentric "
          "coordinates with the square-root trick). Degenerate triangles never yield a point. Draws go block by "
          "block of 4096 triangles (a multinomial over the blocks, then guide tables inside each), so points come "
          "grouped by block; the same seed gives the same cloud whatever the thread count.")
      .input(kMesh, "surface to sample, e.g. the HoloLens spatial-mapping mesh")
      .output(kCloud, "sampled points (with normals when asked)");
}

void MeshSamplerNode::params(ParamBinder& b) {
  b.choice("mode", count_mode_, "count", {{"count", true}, {"density", false}})
      .describe("count: exactly `count` points; density: area x `density` points");
  b.integer("count", count_, 1000000).range(1, 2e9).with_unit("points").describe("number of points (mode count)")
      .when([this] { return count_mode_; });
  b.real("density", density_, 10000).range(1e-6, 1e9).with_unit("points/m^2")
      .describe("points per square metre of surface (mode density)")
      .when([this] { return !count_mode_; });
  b.integer("seed", options_.seed, 0).at_least(0).describe("random seed; same seed, same points");
  b.choice("normals", options_.normals, "none",
           {{"none", SampleNormals::None}, {"face", SampleNormals::Face}, {"vertex", SampleNormals::Vertex}})
      .describe("face: the triangle's normal (winding order); vertex: interpolated vertex normals");
}

void MeshSamplerNode::run(Context& ctx) {
  const auto mesh = ctx.input(kMesh);
  const std::string what = fmt::format("{}: input 'mesh'", ctx.node_id());
  SampleOptions o = options_;
  const MeshAreas areas = measure_areas(*mesh, ctx.threads(), what);
  const double area = areas.total;
  o.count = count_ ? *count_ : count_for_density(area, density_);
  if (o.count == 0)
    throw Error(fmt::format("{}: density {} on {:.4g} m^2 gives no points", what, density_, area));
  auto cloud = std::make_shared<PointCloud>(sample_mesh(*mesh, areas, o, ctx.threads(), what));
  const auto degenerate = static_cast<std::int64_t>(areas.degenerate);
  ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
  ctx.metric("triangles", static_cast<std::int64_t>(mesh->triangles.size()));
  ctx.metric("degenerate_triangles", degenerate);
  ctx.metric("area", area);
  ctx.metric("density", area > 0 ? cloud->size() / area : 0.0);
  ctx.output(kCloud, std::move(cloud));
}

}  // namespace cellmap::mapping
