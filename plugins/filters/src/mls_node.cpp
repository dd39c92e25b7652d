#include "mls_node.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

NodeSpec MlsNode::spec() {
  return NodeSpec("filter.mls", "Moving least squares smoothing onto a local polynomial surface")
      .describe("pcl::MovingLeastSquares's result (no upsampling, SIMPLE projection, Gaussian weight with the "
                "search radius): each point moves along the local plane normal onto the weighted polynomial fit "
                "of its neighbours within radius. Points with fewer than 3 points within radius (itself "
                "included) are dropped, as PCL drops them.")
      .input(kCloud, "points to smooth")
      .output(kCloudOut, "smoothed points, input order; with MLS normals when normals is true");
}

void MlsNode::params(ParamBinder& b) {
  b.real("radius", options_.radius, 0.03).range(1e-6, 100).with_unit("m").describe("search radius");
  b.integer("order", options_.order, 2).range(0, kMaxOrder).describe("polynomial order; 0 or 1 projects onto the local plane");
  b.boolean("normals", options_.normals, false).describe("give the output the MLS surface normals");
  nan_param(b, nan_);
}

void MlsNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto o = options_;
  o.threads = ctx.threads();
  o.stop = [&ctx] { return ctx.cancelled(); };
  Phases phases;
  auto r = mls_smooth(*in, o, &phases);
  ctx.progress(0.95);
  double sq = 0;
  for (std::size_t i = 0; i < r.source.size(); ++i)
    sq += (r.cloud.points[i] - in->points[r.source[i]]).cast<double>().squaredNorm();
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(r.cloud.size()));
  ctx.metric("too_few_neighbors", static_cast<std::int64_t>(r.too_few));
  ctx.metric("plane_only", static_cast<std::int64_t>(r.plane_only));
  ctx.metric("rms_displacement", r.source.empty() ? 0.0 : std::sqrt(sq / static_cast<double>(r.source.size())));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  phases.report(ctx);
  ctx.output(kCloudOut, std::make_shared<PointCloud>(std::move(r.cloud)));
}

}  // namespace cellmap::filters
