#pragma once
#include <cstdint>

#include "cellmap/phases.hpp"
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

struct VoxelGridOptions {
  double leaf = 0.01;          // m, edge of a cubic voxel
  bool nearest = false;        // false: the centroid; true: the input point nearest the centroid
  std::size_t min_points = 1;  // voxels with fewer points give no output
  int threads = 1;
  // Centroids of points alone (no normals, colours, nearest or min_points) from this many points go through
  // buckets on `threads` threads (voxel_buckets.hpp); below it, and for the rest, the full sort. Measured with
  // bench_filters on the idle 2-core VM (the room cloud at 1 cm, medians of 3 processes of 7 runs, ms), buckets
  // on two threads / the sort on one: 30k 2.7 / 0.4, 100k 1.4 / 1.3, 250k 4.4 / 4.3, 600k 8.5 / 14-28.
  std::size_t bucket_points = 250000;
  // The full sort uses one thread below this many points whatever `threads` says: medians of 7, one thread
  // against two: 500k points 14 / 17 ms, 1M 20 / 24, 2M 75 / 56, 4M 97 / 101.
  std::size_t two_thread_points = 1500000;
};

struct VoxelGridStats {
  std::size_t voxels = 0;       // occupied voxels, before min_points
  bool float_indexing = false;  // true: PCL's float arithmetic floor(x * (1/leaf)); false: double (huge extents)
  bool buckets = false;         // true: the centroids came from the buckets, not the full sort
};

// One point per occupied voxel. Voxels are those of PCL's VoxelGrid: floor(p * (1/leaf)) per axis, counted from
// the cloud's minimum, output in PCL's order (x fastest, then y, then z). Indices are 64-bit (or, beyond 2^64
// voxels, compared as triples), so a huge extent with a tiny leaf downsamples correctly where PCL passes the
// cloud through. Throws Error when a voxel coordinate itself would exceed 2^52. Normals are averaged and
// renormalised, colours averaged per channel. `in` must be finite and not empty.
// With `phases`, the time of each phase is recorded there: bounds, then keys, scatter, groups, sums for centroids
// of points alone through the buckets, or sort, groups, reduce through the full sort.
PointCloud voxel_grid(const PointCloud& in, const VoxelGridOptions& options, VoxelGridStats* stats = nullptr,
                      Phases* phases = nullptr);

}  // namespace cellmap::filters
