#include "condition_node.hpp"

#include "cellmap/pcl.hpp"
#include "condition.hpp"

namespace example_pcl {

cellmap::NodeSpec ConditionNode::spec() {
  using cellmap::ParamSpec;
  return cellmap::NodeSpec("example_pcl.keep_between", "Keep the points whose x, y or z lies between two values (pcl::ConditionalRemoval)")
      .input<cellmap::PointCloud>("cloud", "points to filter")
      .output<cellmap::PointCloud>("cloud", "the points kept, in the input's frame; normals and colours are not kept")
      .param(ParamSpec::choice("field", "z", {"x", "y", "z"}).describe("the coordinate compared"))
      .param(ParamSpec::real("min", 0).range(-1e6, 1e6).with_unit("m").describe("keep above this (strictly)"))
      .param(ParamSpec::real("max", 1).range(-1e6, 1e6).with_unit("m").describe("keep below this (strictly)"));
}

ConditionNode::ConditionNode(const cellmap::Params& p)
    : field_(p.get<std::string>("field")), min_(p.get<double>("min")), max_(p.get<double>("max")) {
  if (!(min_ < max_)) throw cellmap::Error("min must be below max: nothing would be kept");
}

void ConditionNode::run(cellmap::Context& ctx) {
  const auto in = ctx.input<cellmap::PointCloud>("cloud");
  const auto kept = keep_between(cellmap::to_pcl_xyz(*in), field_, min_, max_);
  auto out = std::make_shared<cellmap::PointCloud>(cellmap::from_pcl(*kept, in->frame));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.output("cloud", std::move(out));
}

}  // namespace example_pcl
