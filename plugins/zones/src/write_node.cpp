#include "write_node.hpp"

#include "stage_text.hpp"
#include "zone_file.hpp"

namespace cellmap::zones {

NodeSpec WriteNode::spec() {
  return NodeSpec("zones.write", "Writes zones as a zone file that zones.read reads back to the same zones")
      .input(kZones, "the zones");
}
void WriteNode::params(ParamBinder& b) {
  b.output_path("path", path_, "zones.yaml").describe("the zone file to write");
}
void WriteNode::run(Context& ctx) {
  auto set = ctx.input(kZones);
  write_staged(ctx, path_, zones_to_yaml(*set));
  ctx.metric("zones", std::int64_t(set->zones.size()));
}

}  // namespace cellmap::zones
