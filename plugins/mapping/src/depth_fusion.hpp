#pragma once
#include <Eigen/Geometry>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/depth.hpp"
#include "cellmap/types/scans.hpp"
#include "range_bias.hpp"

namespace cellmap::mapping {

struct FusionOptions {
  double min_range = 1.0;   // metres from the sensor, along the ray
  double max_range = 3.3;
  int stride = 1;           // every stride-th pixel in both directions
  std::optional<double> min_brightness;  // drop pixels whose active brightness is below this
  bool icp = false;
  double icp_voxel = 0.05;         // map voxel for ICP, metres
  double icp_max_distance = 0.05;  // correspondence gate, metres (<= icp_voxel)
  int icp_iterations = 20;
  std::size_t icp_points = 3000;   // source points per frame used by ICP
  std::size_t chunk_frames = 0;    // frames loaded at once; 0: 4 per thread, at least 8
  // > 0: the cloud is one point per voxel of this edge, the mean of the points in it, reduced as the frames are
  // fused (VoxelMeans), so it costs the surface seen, not the frames; 0: every point.
  double voxel = 0;
  // > 0: each scan keeps one point per voxel of this edge, the mean of its own points there (rays for a map of
  // this resolution); 0: every point.
  double scan_voxel = 0;
  // > 0: a frame taken in the same cell of this edge as an earlier one, looking the same way (bins of
  // scan_view_angle), gets an empty scan (ScanViews); 0: every frame's scan is kept.
  double scan_view_cell = 0;
  double scan_view_angle = 15;  // degrees
  // Per pixel, m along the ray (radial_bias, BiasField::per_pixel), taken off every measured range (the cut-offs
  // apply to the measured one); empty: none.
  std::vector<float> range_bias;
  // The share of every measured range it reads too long (a scale error), taken off before range_bias.
  double range_scale = 0;
  // A bias of the range alone (the joint alignment's, when it took one), taken off with range_bias at the
  // measured range; empty: none.
  RangeTable range_table;
};

struct FrameCorrection {
  double translation = 0;  // metres the sensor origin moved
  double angle = 0;        // degrees it turned
  bool registered = false;
};

struct FusionResult {
  std::shared_ptr<PointCloud> cloud;
  std::shared_ptr<ScanSet> scans;
  std::vector<Eigen::Isometry3d> poses;      // camera_to_world used for each frame
  std::vector<FrameCorrection> corrections;  // per frame, when ICP ran
  std::size_t pixels = 0;                    // pixels looked at (after stride)
  std::size_t points = 0;                    // pixels made into points, before any reduction
  std::size_t views = 0;                     // with scan_view_cell: frames whose scan was kept (a new view)
  // With `voxel` and a VoxelMeans to add to: these frames' points, each frame reduced on its own, in frame order
  // (what a live run passes on as the frames' delta).
  std::shared_ptr<PointCloud> fresh;
};

class VoxelMeans;
class ScanViews;

// Unprojects one frame: keeps pixels with a ray, a depth, a range inside [min, max] and enough brightness, and
// writes pose * point, the range less the bias (`bias`: bias_table(), empty when there is none) and less
// o.range_table at the measured range. Throws Error
// naming the frame when it asks for brightness the frame lacks.
void unproject_frame(const DepthSequence& seq, std::size_t index, const DepthImage& image, const FusionOptions& o,
                     const std::vector<float>& ray_norms, const std::vector<float>& bias,
                     const Eigen::Isometry3d& pose, std::vector<Eigen::Vector3f>& out);

// Length of every ray: range = depth * scale * |ray| for both range and z-depth sensors.
std::vector<float> ray_norms(const DepthSequence& seq);

// Fuses all frames: in parallel over frames, chunk by chunk so only a chunk's pixels are ever loaded; with ICP,
// frames are registered one after another against the map fused so far (the search itself is parallel).
// `progress` is called from the calling thread between chunks with the fraction done. With options.voxel, the
// frames' reduction is added to `into` when given (a live run's map): with `delta`, frame by frame into its hash,
// and the result's cloud is then `fresh`, the frames' own points (a few frames of a walk as it streams); without,
// sorted a batch at a time and added at the end (a whole walk). Otherwise the cloud is the frames' means. Either
// way the scans' points are then a cloud of their own. With options.scan_view_cell, the views seen so far are
// `views` (a live run's, carried from call to call), or the walk's own when it is null.
FusionResult fuse_depth(const DepthSequence& seq, const FusionOptions& options, int threads,
                        const std::function<void(double)>& progress = {}, VoxelMeans* into = nullptr,
                        bool delta = false, ScanViews* views = nullptr);

// Nothing to map is an error: when `r` holds no point, throws one line naming the first frame, the pixels looked
// at, the cut-offs, the ranges the frames did measure (their median) and the sequence's scale_check.
void check_fused(const DepthSequence& seq, const FusionOptions& o, const FusionResult& r);

// Checks that a sequence is usable (rays match the size, a load function, frames present); Error otherwise.
void check_sequence(const DepthSequence& seq);

}  // namespace cellmap::mapping
