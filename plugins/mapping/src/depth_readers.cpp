#include "depth_readers.hpp"

namespace cellmap::mapping {

void report_sequence(Context& ctx, const DepthSequence& seq) {
  ctx.metric("frames", static_cast<std::int64_t>(seq.frames.size()));
  ctx.metric("width", static_cast<std::int64_t>(seq.width));
  ctx.metric("height", static_cast<std::int64_t>(seq.height));
  std::int64_t rays = 0;
  for (const auto& r : seq.rays) rays += r.squaredNorm() > 0;
  ctx.metric("valid_rays", rays);
}

void pinhole_params(ParamBinder& b, Pinhole& camera, std::function<bool()> applies) {
  const Pinhole d;
  ParamBinding* bound[] = {
      &b.real("fx", camera.fx, d.fx).at_least(1e-6).with_unit("px").describe("focal length x"),
      &b.real("fy", camera.fy, d.fy).at_least(1e-6).with_unit("px").describe("focal length y"),
      &b.real("cx", camera.cx, d.cx).with_unit("px").describe("principal point x (column)"),
      &b.real("cy", camera.cy, d.cy).with_unit("px").describe("principal point y (row)")};
  if (applies)
    for (ParamBinding* p : bound) p->when(applies);
}

}  // namespace cellmap::mapping
