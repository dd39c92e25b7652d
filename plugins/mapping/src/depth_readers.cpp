#include "nodes.hpp"

namespace cellmap::mapping {

NodeSpec& add_pinhole_params(NodeSpec& spec) {
  const Pinhole d;
  return spec.param(ParamSpec::real("fx", d.fx).at_least(1e-6).with_unit("px").describe("focal length x"))
      .param(ParamSpec::real("fy", d.fy).at_least(1e-6).with_unit("px").describe("focal length y"))
      .param(ParamSpec::real("cx", d.cx).with_unit("px").describe("principal point x (column)"))
      .param(ParamSpec::real("cy", d.cy).with_unit("px").describe("principal point y (row)"));
}

Pinhole read_pinhole_params(const Params& p) {
  return {p.get<double>("fx"), p.get<double>("fy"), p.get<double>("cx"), p.get<double>("cy")};
}

}  // namespace cellmap::mapping
