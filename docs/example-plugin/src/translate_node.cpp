#include "translate.hpp"

namespace example {

cellmap::NodeSpec Translate::spec() {
  using cellmap::ParamSpec;
  return cellmap::NodeSpec("example.translate", "Move every point by a fixed offset")
      .input<cellmap::PointCloud>("cloud", "points to move")
      .output<cellmap::PointCloud>("cloud", "the moved points, normals unchanged")
      .param(ParamSpec::vector("offset", {0, 0, 0}, 3).range(-1000, 1000).with_unit("m").describe("x y z offset"));
}

Translate::Translate(const cellmap::Params& p) {
  const auto v = p.get<std::vector<double>>("offset");
  offset_ = Eigen::Vector3f(float(v[0]), float(v[1]), float(v[2]));
}

void Translate::run(cellmap::Context& ctx) {
  auto in = ctx.input<cellmap::PointCloud>("cloud");
  if (in->empty()) throw cellmap::Error("input cloud is empty");
  auto out = std::make_shared<cellmap::PointCloud>(*in);
  for (auto& p : out->points) p += offset_;
  ctx.metric("points", static_cast<std::int64_t>(out->size()));
  ctx.output("cloud", std::move(out));
}

}  // namespace example
