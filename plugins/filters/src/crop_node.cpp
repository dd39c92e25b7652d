#include "crop_node.hpp"

#include <fmt/format.h>

#include "cellmap/kit/keep_points.hpp"

namespace cellmap::filters {

NodeSpec CropNode::spec() {
  return NodeSpec("filter.crop", "Keeps the points inside (or outside) a box, a sphere or a half-space")
      .describe("A sphere about the robot base with its reach as radius keeps what the robot can touch. Boundaries "
                "count as inside. Only the parameters of the chosen shape may be set.")
      .input(kCloud, "points")
      .output(kCloudOut, "the kept points, input order");
}

void CropNode::params(ParamBinder& b) {
  auto& r = region_;
  const auto shape_is = [&r](CropShape s) { return [&r, s] { return r.shape == s; }; };
  b.choice("shape", r.shape, "box", {{"box", CropShape::Box}, {"sphere", CropShape::Sphere}, {"halfspace", CropShape::HalfSpace}})
      .describe("region");
  b.choice("keep", r.keep_inside, "inside", {{"inside", true}, {"outside", false}}).describe("which side stays");
  b.vector("min", r.min, {-1, -1, -1}, 3).with_unit("m").describe("box: low corner (axis-aligned)").when(shape_is(CropShape::Box));
  b.vector("max", r.max, {1, 1, 1}, 3).with_unit("m").describe("box: high corner").when(shape_is(CropShape::Box))
      .check([&r] { return (r.min.array() <= r.max.array()).all(); }, "box max is below min on some axis");
  b.vector("center", r.center, {0, 0, 0}, 3).with_unit("m").describe("sphere: centre").when(shape_is(CropShape::Sphere));
  b.real("radius", r.radius, 1.0).range(0, 1e6).with_unit("m").describe("sphere: radius").when(shape_is(CropShape::Sphere));
  b.vector("plane", r.plane, {0, 0, 1, 0}, 4).describe(
       "halfspace: [a, b, c, d]; inside is a x + b y + c z + d <= 0 (with x in m); (a, b, c) must not be zero")
      .when(shape_is(CropShape::HalfSpace))
      .check([&r] { return r.plane.head<3>().norm() != 0; }, "plane normal (a, b, c) is zero");
  nan_param(b, nan_);
}

void CropNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input(kCloud), kCloud.name(), nan_, &dropped);
  auto out = std::make_shared<PointCloud>(kit::keep_points(*in, crop_keep(in->points, region_, ctx.threads())));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output(kCloudOut, std::move(out));
}

}  // namespace cellmap::filters
