#include "cloud_stats.hpp"
#include "cloud_stats_node.hpp"

namespace cellmap::io {

NodeSpec CloudStatsNode::spec() {
  return NodeSpec("io.cloud_stats", "Reports a cloud's size, bounding box and centroid; passes it on unchanged")
      .describe("The output is the input itself (the same shared value, no copy). One pass over the points.")
      .input(kCloud, "any cloud, empty allowed")
      .output(kCloudOut, "the input, unchanged");
}

void CloudStatsNode::run(Context& ctx) {
  auto cloud = ctx.input(kCloud);
  const CloudStats s = compute_stats(*cloud, ctx.threads());
  ctx.metric("points", static_cast<std::int64_t>(s.points));
  ctx.metric("has_normals", static_cast<std::int64_t>(s.has_normals));
  if (s.points > 0) {
    ctx.metric("bbox_min", std::vector<double>{s.min.x(), s.min.y(), s.min.z()});
    ctx.metric("bbox_max", std::vector<double>{s.max.x(), s.max.y(), s.max.z()});
    ctx.metric("centroid", std::vector<double>{s.centroid.x(), s.centroid.y(), s.centroid.z()});
  }
  ctx.output(kCloudOut, std::move(cloud));
}

}  // namespace cellmap::io
