#include "statistical_outlier_node.hpp"

#include <fmt/format.h>

#include "cellmap/kit/keep_points.hpp"

namespace cellmap::filters {

NodeSpec StatisticalOutlierNode::spec() {
  return NodeSpec("filter.statistical_outlier", "Removes points whose mean k-NN distance is unusually large")
      .describe("Keeps the points pcl::StatisticalOutlierRemoval keeps: a point goes when its mean distance to its "
                "mean_k nearest neighbours exceeds mean + std_mul * stddev over the cloud.")
      .input(kCloud, "points to clean")
      .output(kCloudOut, "kept points, in input order");
}

void StatisticalOutlierNode::params(ParamBinder& b) {
  b.integer("mean_k", options_.mean_k, 50).range(1, 10000).describe("nearest neighbours averaged per point");
  b.real("std_mul", options_.std_mul, 1.0).range(0, 100).describe("standard deviations above the mean allowed");
  nan_param(b, nan_);
}

void StatisticalOutlierNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto o = options_;
  o.threads = ctx.threads();
  const auto r = statistical_outlier(in->points, o);
  ctx.progress(0.9);
  auto out = std::make_shared<PointCloud>(kit::keep_points(*in, r.keep));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("removed", static_cast<std::int64_t>(in->size() - out->size()));
  ctx.metric("threshold", r.threshold);
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace cellmap::filters
