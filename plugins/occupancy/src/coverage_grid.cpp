#include "coverage_grid.hpp"

#include <algorithm>
#include <cmath>

namespace cellmap::occupancy {

namespace {
int cells_along(double lo, double hi, double leaf) {
  return std::max(1, static_cast<int>(std::ceil((hi - lo) / leaf - 1e-9)));
}
}  // namespace

CoverageGrid::CoverageGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf)
    : box_(lo, leaf, cells_along(lo[0], hi[0], leaf), cells_along(lo[1], hi[1], leaf), cells_along(lo[2], hi[2], leaf)) {
  state_.assign(box_.cells(), kUnknown);
}

}  // namespace cellmap::occupancy
