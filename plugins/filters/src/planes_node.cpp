#include "planes_node.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

NodeSpec PlanesNode::spec() {
  return NodeSpec("filter.planes", "RANSAC plane detection; projects points near a plane onto it")
      .describe("Finds up to max_planes planes one after another (each on the points earlier planes left), each "
                "refitted by least squares to its inliers like PCL's SACSegmentation with optimised coefficients. "
                "Points within project_distance of a plane are projected onto the nearest one, which sharpens "
                "objects standing on floors and tables. The planes go to the run report as "
                "plane_<i>_normal = [a, b, c, d] (unit normal; normal towards the origin, or up for a plane "
                "through it) and plane_<i>_inliers, largest first.")
      .input(kCloud, "points")
      .output(kCloudOut, "the input with points near a plane projected onto it, input order")
      .output(kPlanes, "plane_<i>_normal and plane_<i>_inliers, as in the run report");
}

void PlanesNode::params(ParamBinder& b) {
  b.integer("max_planes", options_.max_planes, 1).range(1, 100).describe("planes to look for at most");
  b.real("distance", options_.distance, 0.01).range(1e-6, 10).with_unit("m").describe("RANSAC inlier threshold");
  b.integer("min_inliers", options_.min_inliers, 1000).range(3, 1e12).describe("a smaller best plane ends the search");
  b.integer("iterations", options_.iterations, 1000).range(1, 1e7).describe("RANSAC hypotheses per plane at most");
  b.real("probability", options_.probability, 0.99).range(0, 0.999999).describe(
      "stop a plane's search once a better plane is this unlikely (PCL's rule); 0 always runs every iteration");
  b.integer("sample", options_.sample, 50000).range(1000, 1e9).describe(
      "random points each hypothesis is scored on; the 8 best are then scored on every point");
  b.real("project_distance", options_.project_distance, 0.01).range(0, 10).with_unit("m").describe(
      "points at most this far from a found plane are projected onto the nearest one; 0: no projection");
  b.integer("seed", options_.seed, 1).range(0, 9.2e18).describe("random seed; the result does not depend on threads");
  nan_param(b, nan_);
}

void PlanesNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto o = options_;
  o.threads = ctx.threads();
  const auto planes = detect_planes(in->points, o);
  ctx.progress(0.8);
  auto out = std::make_shared<PointCloud>(*in);
  const auto moved = project_onto_planes(*out, planes, o.project_distance);
  auto report = std::make_shared<MetricReport>();
  for (std::size_t i = 0; i < planes.size(); ++i) {
    const auto& c = planes[i].coefficients;
    const std::vector<double> v{c[0], c[1], c[2], c[3]};
    const auto inl = static_cast<std::int64_t>(planes[i].inliers);
    ctx.metric(fmt::format("plane_{}_normal", i), v);
    ctx.metric(fmt::format("plane_{}_inliers", i), inl);
    report->values.emplace_back(fmt::format("plane_{}_normal", i), v);
    report->values.emplace_back(fmt::format("plane_{}_inliers", i), inl);
  }
  ctx.metric("planes", static_cast<std::int64_t>(planes.size()));
  ctx.metric("projected", static_cast<std::int64_t>(moved));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output(kCloudOut, std::move(out));
  ctx.output(kPlanes, std::move(report));
}

}  // namespace cellmap::filters
