#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace cellmap::filters::bench {

// A room as a depth sensor sees it: floor, ceiling and four walls of a 5 x 4 x 2.6 m room, a table with legs,
// boxes on the floor and table, points spread by area, Gaussian noise (2.5 mm) and 0.5% stray points in the
// room's volume. Deterministic for a seed.
std::vector<Eigen::Vector3f> room_cloud(std::size_t points, std::uint32_t seed = 42);

}  // namespace cellmap::filters::bench
