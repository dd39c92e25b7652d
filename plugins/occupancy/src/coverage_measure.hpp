#pragma once
// occupancy.coverage's second stage: what of the reach is seen. The seen surface is the occupied cells within
// reach; the unseen surface is the unknown cells within reach that border known free space (frontier cells:
// where the space the walk looked through ends without a surface). The robot's own cells count as neither.
#include <cstddef>
#include <vector>

#include "coverage_grid.hpp"

namespace cellmap::occupancy {

struct Coverage {
  std::size_t seen = 0;                // occupied cells within reach
  std::vector<std::size_t> unseen;     // frontier cells within reach, by index, in index order
  std::size_t free = 0;                // free cells within reach
  double share() const {               // of the reachable surface, the part unseen; 1 when none is known
    const std::size_t all = seen + unseen.size();
    return all ? double(unseen.size()) / double(all) : 1.0;
  }
};

// Cells whose centre lies within `reach` of the grid frame's origin.
Coverage measure_coverage(const CoverageGrid& grid, double reach);

// The unseen cells in connected patches (cells sharing a face, an edge or a corner), the largest first (ties:
// the lowest first cell index first).
std::vector<std::vector<std::size_t>> unseen_patches(const CoverageGrid& grid, const std::vector<std::size_t>& unseen);

}  // namespace cellmap::occupancy
