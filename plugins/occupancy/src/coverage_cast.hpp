#pragma once
// occupancy.coverage's first stage: the scans cast into the grid, free and occupied cells by OctoMap's sensor
// model (a hit +0.85 log-odds, a miss -0.41, each cell updated once per scan), without clamping.
#include <Eigen/Geometry>

#include "cellmap/types/scans.hpp"
#include "coverage_grid.hpp"

namespace cellmap::occupancy {

struct CastOptions {
  double reach = 1.3;   // only rays that pass within this of the base's origin are cast [m]
  int ray_step = 1;     // every n-th point of a scan
  int threads = 1;
};

struct CastStats {
  std::size_t rays = 0;     // cast: one per endpoint cell of a scan, plus rays ending outside the grid
  std::size_t points = 0;   // points looked at (every ray_step-th)
};

// Sets every cell of `grid` free or occupied as the scans (moved by `to_grid` into the grid's frame) see it;
// cells no ray reaches stay unknown. Throws Error naming `what`, the scan and the point for a non-finite one.
CastStats cast_scans(CoverageGrid& grid, const ScanSet& scans, const Eigen::Isometry3d& to_grid,
                     const CastOptions& options, const std::string& what);

}  // namespace cellmap::occupancy
