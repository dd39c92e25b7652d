#include "translate_node.hpp"

#include "translate.hpp"

namespace example {

cellmap::NodeSpec TranslateNode::spec() {
  return cellmap::NodeSpec("example.translate", "Move every point by a fixed offset")
      .input<cellmap::PointCloud>("cloud", "points to move")
      .output<cellmap::PointCloud>("cloud", "the moved points, normals unchanged");
}

void TranslateNode::params(cellmap::ParamBinder& b) {
  b.vector("offset", offset_, {0, 0, 0}, 3).range(-1000, 1000).with_unit("m").describe("x y z offset");
}

void TranslateNode::run(cellmap::Context& ctx) {
  auto in = ctx.input<cellmap::PointCloud>("cloud");
  if (in->empty()) throw cellmap::Error("input cloud is empty");
  auto out = std::make_shared<cellmap::PointCloud>(translate(*in, offset_));
  ctx.metric("points", static_cast<std::int64_t>(out->size()));
  ctx.output("cloud", std::move(out));
}

}  // namespace example
