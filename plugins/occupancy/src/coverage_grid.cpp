#include "coverage_grid.hpp"

#include <algorithm>
#include <cmath>

namespace cellmap::occupancy {

CoverageGrid::CoverageGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf) : lo_(lo), leaf_(leaf), inv_leaf_(1 / leaf) {
  for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / leaf - 1e-9)));
  state_.assign(std::size_t(n_[0]) * std::size_t(n_[1]) * std::size_t(n_[2]), kUnknown);
}

}  // namespace cellmap::occupancy
