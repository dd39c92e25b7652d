#include "merge_node.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

NodeSpec MergeNode::spec() {
  return NodeSpec("filter.merge", "Concatenates clouds of the same frame")
      .describe("Points in wiring order. Normals and colours survive only when every input has them (the "
                "normals_kept / colors_kept metrics say). Clouds in different frames are refused: transform them first.")
      .input(kClouds, "clouds to concatenate, in order")
      .output(kCloud, "all points");
}

void MergeNode::params(ParamBinder& b) { nan_param(b, nan_); }

void MergeNode::run(Context& ctx) {
  auto raw = ctx.inputs(kClouds);
  std::vector<std::shared_ptr<const PointCloud>> parts;
  std::size_t dropped = 0;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    std::size_t d = 0;
    parts.push_back(usable_cloud(raw[i], fmt::format("clouds[{}]", i), nan_, &d));
    dropped += d;
  }
  auto out = std::make_shared<PointCloud>(merge_clouds(parts));
  ctx.metric("inputs", static_cast<std::int64_t>(parts.size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("normals_kept", static_cast<std::int64_t>(out->has_normals()));
  ctx.metric("colors_kept", static_cast<std::int64_t>(out->has_colors()));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output(kCloud, std::move(out));
}

}  // namespace cellmap::filters
