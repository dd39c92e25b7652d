#pragma once
// occupancy.coverage's last stage: where a person stands to see the largest unseen patches. For each patch,
// places at the eye's height on rings about it are tried; a place counts the patch's cells its sight lines reach
// through known free space (or through the patch's own unseen cells), and the place that sees most is chosen.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "coverage_grid.hpp"

namespace cellmap::occupancy {

struct StandpointOptions {
  double head_height = 1.6;    // the eye above the ground a person stands on [m]
  double eye = 1.6;            // the eye along the grid's z (coverage_level.hpp) [m]
  double floor = 0;            // that ground along the grid's z: a body fills the column from it to the eye [m]
  double min_distance = 1.0;   // from the eye to the patch's centre [m]
  double max_distance = 3.0;
  int patches = 3;             // the largest this many patches get a standpoint each
  int min_patch = 4;           // cells: smaller patches get none
  double walked = 0;           // rays are walked only this far from the origin: beyond, a cell is passable unless occupied
};

struct Standpoint {
  Eigen::Vector3d eye = Eigen::Vector3d::Zero();
  Eigen::Vector3d look = Eigen::Vector3d::UnitX();  // unit, towards the patch's centre
  std::size_t patch_cells = 0;
  std::size_t seen_cells = 0;  // of the patch's sampled cells (at most kTargets), how many the eye sees
};

// `unseen` holds 1 for every unseen cell of the grid; `patches` as unseen_patches gives them, largest first.
std::vector<Standpoint> find_standpoints(const CoverageGrid& grid, const std::vector<std::vector<std::size_t>>& patches,
                                         const std::vector<std::uint8_t>& unseen, const StandpointOptions& options);

}  // namespace cellmap::occupancy
