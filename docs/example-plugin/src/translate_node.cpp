#include "translate_node.hpp"

#include "translate.hpp"

namespace example {

cellmap::NodeSpec TranslateNode::spec() {
  return cellmap::NodeSpec("example.translate", "Move every point by a fixed offset")
      .input(kCloud, "points to move")
      .output(kCloudOut, "the moved points, normals unchanged");
}

void TranslateNode::params(cellmap::ParamBinder& b) {
  b.vector("offset", offset_, {0, 0, 0}, 3).range(-1000, 1000).with_unit("m").describe("x y z offset");
}

void TranslateNode::run(cellmap::Context& ctx) {
  auto in = ctx.input(kCloud);
  if (in->empty()) throw cellmap::Error("input cloud is empty");
  auto out = std::make_shared<cellmap::PointCloud>(translate(*in, offset_));
  ctx.metric("points", static_cast<std::int64_t>(out->size()));
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace example
