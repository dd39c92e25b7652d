#pragma once
#include <cstddef>

#include "cellmap/sdk.hpp"

namespace cellmap::eval {

// Two occupancy maps of the same frame compared voxel by voxel at their finest resolution, a coarse occupied leaf
// standing for every finest voxel it covers. A voxel of one map agrees when the other holds an occupied voxel within
// `tolerance` voxels on each axis (Chebyshev distance); at tolerance 0 only the same voxel does.
struct MapAgreement {
  std::size_t map_voxels = 0;
  std::size_t reference_voxels = 0;
  std::size_t map_agreeing = 0;        // map voxels with a reference voxel within tolerance
  std::size_t reference_agreeing = 0;  // reference voxels with a map voxel within tolerance
  std::size_t equal_voxels = 0;        // voxels occupied in both (tolerance 0; the same count either way)
  double resolution = 0;
};

// Throws a one-line Error when a map has no tree or no occupied voxel, or when the frames or the finest
// resolutions differ. `threads`: the lookups run in parallel.
MapAgreement compare_maps(const OccupancyMap& map, const OccupancyMap& reference, int tolerance, int threads = 1);

// eval.map_agreement: how far a map (e.g. a live run's) equals a reference map (the batch run's of the same frames).
class MapAgreementNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kMap{"map"};
  static constexpr Input<OccupancyMap> kReference{"reference"};
  static constexpr Output<MetricReport> kMetrics{"metrics"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  int tolerance_ = 1;
};

}  // namespace cellmap::eval
