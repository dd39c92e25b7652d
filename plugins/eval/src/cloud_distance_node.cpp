#include "cloud_distance_node.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>

#include "cloud_distance.hpp"

namespace cellmap::eval {

NodeSpec CloudDistanceNode::spec() {
  NodeSpec s("eval.cloud_distance", "Cloud-to-cloud distances to a reference: mean, RMS, Hausdorff, percentiles, histogram");
  s.describe(
       "For every point of `cloud` the distance to its nearest neighbour in `reference` (as CloudCompare's C2C "
       "without a local model), and the other way round. Points farther than max_distance from the other cloud are "
       "outside the overlap and left out, as the paper compared only the overlapping parts of the two scans.")
      .input(kCloud, "the compared cloud (e.g. the HoloLens map)")
      .input(kReference, "the reference cloud (e.g. the ground truth scan)")
      .output(kMetrics, "the figures, for a report node");
  return s;
}

void CloudDistanceNode::params(ParamBinder& b) {
  b.real("max_distance", max_distance_, 0.0).at_least(0).with_unit("m").describe("overlap: distances above it are left out; 0 keeps all");
  b.integer("bins", bins_, 50).range(1, 10000).describe("histogram bins");
  b.real("histogram_max", histogram_max_, 0.0).at_least(0).with_unit("m").describe("histogram upper end; 0: max_distance, else the largest distance");
  b.boolean("both_directions", both_, true).describe("also reference -> cloud (Hausdorff both ways); off halves the time");
  b.output_path("csv", csv_).make_optional().describe("histogram CSV; unset: not written");
}

namespace {
void check(const PointCloud& c, const std::string& port) {
  if (c.empty()) throw Error("eval.cloud_distance: input '" + port + "' is empty");
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!c.points[i].allFinite())
      throw Error("eval.cloud_distance: input '" + port + "' point " + std::to_string(i) + " is not finite");
}
}  // namespace

void CloudDistanceNode::run(Context& ctx) {
  const auto a = ctx.input(kCloud);
  const auto b = ctx.input(kReference);
  check(*a, kCloud.name());
  check(*b, kReference.name());
  if (a->frame != b->frame)
    ctx.log().warn("cloud is in frame '{}', reference in '{}': distances assume they are the same", a->frame, b->frame);
  const auto t0 = std::chrono::steady_clock::now();
  const DistanceStats ab = summarize(nearest_distances(a->points, b->points, ctx.threads(), max_distance_), max_distance_, bins_, histogram_max_);
  ctx.progress(both_ ? 0.5 : 1.0);
  DistanceStats ba;
  if (both_) ba = summarize(nearest_distances(b->points, a->points, ctx.threads(), max_distance_), max_distance_, bins_, histogram_max_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!csv_.empty()) write_histogram_csv(ctx.stage_file(csv_), ab, ba);

  auto report = std::make_shared<MetricReport>();
  auto put = [&](const std::string& name, MetricValue v) {
    ctx.metric(name, v);
    report->values.emplace_back(name, std::move(v));
  };
  put("mean", ab.mean);
  put("rms", ab.rms);
  put("std", ab.std);
  put("hausdorff_cloud_to_reference", ab.max);
  for (std::size_t i = 0; i < kPercentiles.size(); ++i)
    put("p" + std::to_string(static_cast<int>(kPercentiles[i])), ab.percentiles[i]);
  put("points", static_cast<std::int64_t>(ab.count));
  put("excluded", static_cast<std::int64_t>(ab.excluded));
  put("overlap_fraction", double(ab.count) / double(ab.count + ab.excluded));
  put("histogram", ab.histogram);
  put("histogram_bin_width", ab.bin_width);
  if (both_) {
    put("reference_mean", ba.mean);
    put("hausdorff_reference_to_cloud", ba.max);
    put("reference_overlap_fraction", double(ba.count) / double(ba.count + ba.excluded));
    put("hausdorff", std::max(ab.max, ba.max));
  }
  put("seconds", seconds);
  ctx.output(kMetrics, report);
}

}  // namespace cellmap::eval
