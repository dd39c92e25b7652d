#include "crop.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace cellmap::filters {

bool inside(const CropRegion& r, const Eigen::Vector3f& pf) {
  const Eigen::Vector3d p = pf.cast<double>();
  switch (r.shape) {
    case CropShape::Box: return (p.array() >= r.min.array()).all() && (p.array() <= r.max.array()).all();
    case CropShape::Sphere: return (p - r.center).squaredNorm() <= r.radius * r.radius;
    case CropShape::HalfSpace: return r.plane.head<3>().dot(p) + r.plane[3] <= 0;
  }
  return false;
}

std::vector<std::uint8_t> crop_keep(const std::vector<Eigen::Vector3f>& points, const CropRegion& r, int threads) {
  std::vector<std::uint8_t> keep(points.size());
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
  for (std::size_t i = 0; i < points.size(); ++i) keep[i] = inside(r, points[i]) == r.keep_inside;
  return keep;
}

NodeSpec CropNode::spec() {
  return NodeSpec("filter.crop", "Keeps the points inside (or outside) a box, a sphere or a half-space")
      .describe("A sphere about the robot base with its reach as radius keeps what the robot can touch. Boundaries "
                "count as inside. Only the parameters of the chosen shape may be set.")
      .input<PointCloud>("cloud", "points")
      .output<PointCloud>("cloud", "the kept points, input order")
      .param(ParamSpec::choice("shape", "box", {"box", "sphere", "halfspace"}).describe("region"))
      .param(ParamSpec::choice("keep", "inside", {"inside", "outside"}).describe("which side stays"))
      .param(ParamSpec::vector("min", {-1, -1, -1}, 3).with_unit("m").describe("box: low corner (axis-aligned)"))
      .param(ParamSpec::vector("max", {1, 1, 1}, 3).with_unit("m").describe("box: high corner"))
      .param(ParamSpec::vector("center", {0, 0, 0}, 3).with_unit("m").describe("sphere: centre"))
      .param(ParamSpec::real("radius", 1.0).range(0, 1e6).with_unit("m").describe("sphere: radius"))
      .param(ParamSpec::vector("plane", {0, 0, 1, 0}, 4).describe(
          "halfspace: [a, b, c, d]; inside is a x + b y + c z + d <= 0 (with x in m); (a, b, c) must not be zero"))
      .param(nan_param());
}

CropNode::CropNode(const Params& p) {
  const auto shape = p.get<std::string>("shape");
  region_.keep_inside = p.get<std::string>("keep") == "inside";
  const auto vec3 = [&](const char* name) {
    const auto v = p.get<std::vector<double>>(name);
    if (v.size() != 3) throw ParamError(name, fmt::format("{} needs 3 values, got {}", name, v.size()));
    return Eigen::Vector3d(v[0], v[1], v[2]);
  };
  if (shape == "box") {
    region_.shape = CropShape::Box;
    region_.min = vec3("min");
    region_.max = vec3("max");
    if (!(region_.min.array() <= region_.max.array()).all()) throw ParamError("max", "box max is below min on some axis");
  } else if (shape == "sphere") {
    region_.shape = CropShape::Sphere;
    region_.center = vec3("center");
    region_.radius = p.get<double>("radius");
    if (!(region_.radius >= 0)) throw ParamError("radius", "radius must not be negative");
  } else {
    region_.shape = CropShape::HalfSpace;
    const auto v = p.get<std::vector<double>>("plane");
    if (v.size() != 4) throw ParamError("plane", fmt::format("plane needs 4 values, got {}", v.size()));
    region_.plane = Eigen::Vector4d(v[0], v[1], v[2], v[3]);
    if (region_.plane.head<3>().norm() == 0) throw ParamError("plane", "plane normal (a, b, c) is zero");
  }
  nan_ = read_nan(p);
}

void CropNode::run(Context& ctx) {
  std::size_t dropped = 0;
  auto in = usable_cloud(ctx.input<PointCloud>("cloud"), "cloud", nan_, &dropped);
  auto out = std::make_shared<PointCloud>(select_mask(*in, crop_keep(in->points, region_, ctx.threads())));
  ctx.metric("points_in", static_cast<std::int64_t>(in->size()));
  ctx.metric("points_out", static_cast<std::int64_t>(out->size()));
  ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  ctx.output("cloud", std::move(out));
}

}  // namespace cellmap::filters
