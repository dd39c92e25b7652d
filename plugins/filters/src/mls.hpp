#pragma once
#include <functional>
#include <cstdint>
#include <vector>

#include "cellmap/phases.hpp"
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

// The highest polynomial order the fit supports.
constexpr int kMaxOrder = 5;

struct MlsOptions {
  double radius = 0.03;  // m
  int order = 2;         // polynomial order; 0 or 1: projection onto the local plane only
  bool normals = false;  // output the MLS surface normals
  int threads = 1;
  // Asked before each block of cells, on every thread (so thread-safe); once it says true the blocks left are
  // skipped and mls_smooth throws Cancelled: a live pass the walk's end abandons waits out no smoothing.
  std::function<bool()> stop;
};

struct MlsOutput {
  PointCloud cloud;                  // smoothed points, input order
  std::vector<std::uint32_t> source;  // input index of each output point
  std::size_t too_few = 0;            // points dropped: fewer than 3 points (itself included) within radius
  std::size_t plane_only = 0;         // points with too few neighbours for the polynomial: projected on the plane
};

// Moving least squares as pcl::MovingLeastSquares computes it with its defaults (no upsampling, SIMPLE
// projection, Gaussian weight exp(-d^2/radius^2) about the point's projection on the local PCA plane): each
// point moves to the fitted polynomial's height above its projection. Same neighbour test as PCL (float squared
// distance < float(radius^2)), points with fewer than 3 neighbours dropped as PCL drops them. Neighbours come from
// a hashed grid of radius-wide cells, and the weighted normal equations are built from the 15 moments a
// quadratic needs instead of a dense design matrix.
// With `phases`, the time of each phase (grid, fit, gather) is recorded there.
MlsOutput mls_smooth(const PointCloud& in, const MlsOptions& o, Phases* phases = nullptr);

}  // namespace cellmap::filters
