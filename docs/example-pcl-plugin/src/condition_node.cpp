#include "condition_node.hpp"

#include "cellmap/pcl.hpp"
#include "condition.hpp"

namespace example_pcl {

cellmap::NodeSpec ConditionNode::spec() {
  return cellmap::NodeSpec("example_pcl.keep_between", "Keep the points whose x, y or z lies between two values (pcl::ConditionalRemoval)")
      .input(kCloud, "points to filter")
      .output(kCloudOut, "the points kept, in the input's frame; normals and colours are not kept");
}

void ConditionNode::params(cellmap::ParamBinder& b) {
  b.choice("field", field_, "z", {"x", "y", "z"}).describe("the coordinate compared");
  b.real("min", min_, 0).range(-1e6, 1e6).with_unit("m").describe("keep above this (strictly)");
  b.real("max", max_, 1).range(-1e6, 1e6).with_unit("m").describe("keep below this (strictly)")
      .check([this] { return min_ < max_; }, "min must be below max: nothing would be kept");
}

void ConditionNode::run(cellmap::Context& ctx) {
  const auto in = ctx.input(kCloud);
  const auto kept = keep_between(cellmap::to_pcl_xyz(*in), field_, min_, max_);
  auto out = std::make_shared<cellmap::PointCloud>(cellmap::from_pcl(*kept, in->frame));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace example_pcl
