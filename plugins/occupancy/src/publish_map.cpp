#include "publish_map.hpp"

#include "tree_ops.hpp"

namespace cellmap::occupancy {

void publish_map(Context& ctx, const Output<OccupancyMap>& port, std::shared_ptr<const octomap::OcTree> tree,
                 const std::string& frame) {
  const CellCounts c = count_cells(*tree);
  ctx.metric("occupied", std::int64_t(c.occupied));
  ctx.metric("free", std::int64_t(c.free));
  ctx.metric("leaves", std::int64_t(c.leaves));
  ctx.metric("resolution", tree->getResolution());
  auto map = std::make_shared<OccupancyMap>();
  map->tree = std::move(tree);
  map->frame = frame;
  ctx.output(port, std::move(map));
}

}  // namespace cellmap::occupancy
