#include "radius_outlier_node.hpp"

#include <fmt/format.h>

#include "cellmap/kit/keep_points.hpp"

namespace cellmap::filters {

NodeSpec RadiusOutlierNode::spec() {
  return NodeSpec("filter.radius_outlier", "Removes points with too few neighbours within a radius")
      .describe("Keeps exactly the points pcl::RadiusOutlierRemoval keeps: those with at least min_neighbors other "
                "points within radius.")
      .input(kCloud, "points to clean")
      .output(kCloudOut, "the points that have enough neighbours, in input order");
}

void RadiusOutlierNode::params(ParamBinder& b) {
  b.real("radius", options_.radius, 0.05).range(1e-6, 100).with_unit("m").describe("neighbourhood radius");
  b.integer("min_neighbors", options_.min_neighbors, 9).range(0, 100000)
      .describe("other points needed within radius for a point to stay");
  nan_param(b, nan_);
}

void RadiusOutlierNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto o = options_;
  o.threads = ctx.threads();
  const auto keep = radius_outlier_keep(in->points, o);
  ctx.progress(0.9);
  auto out = std::make_shared<PointCloud>(kit::keep_points(*in, keep));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("removed", static_cast<std::int64_t>(in->size() - out->size()));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace cellmap::filters
