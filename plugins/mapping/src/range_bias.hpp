#pragma once
#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// A time-of-flight sensor's systematic range error, the form of the paper's Tables I-II: a bias on the optical
// axis plus one growing with the squared ray angle towards the edge. Measured ranges are too long by
//   bias(pixel) = offset + edge * (angle(ray, axis) / widest angle)^2,
// the angle taken from the optical axis, the ray table's z (or -z, for a table whose rays look along -z).
struct RangeBias {
  double offset = 0;  // m
  double edge = 0;    // m at the widest ray
  bool zero() const { return offset == 0 && edge == 0; }
};

// (angle / widest angle)^2 per pixel; 0 for a pixel without a ray.
std::vector<float> edge_factors(const DepthSequence& seq);

// Per pixel: depth units' metres to take off (bias / |ray|), so that (metres - table[i]) * ray is the corrected
// point whether the sequence stores range along the ray or z-depth.
std::vector<float> bias_table(const DepthSequence& seq, const RangeBias& bias);

struct FloorCalibrationOptions {
  Eigen::Vector3d up{0, 1, 0};  // world frame: HoloLens world coordinates are y-up
  double min_range = 1.0, max_range = 3.3;  // m, measured range, as the fuser's cut-off
  std::size_t max_samples = 150000;         // floor pixels the fit uses at most (evenly spread over frames)
  double gate = 0.04;                       // m: pixels this close to the floor's height take part at first
};

struct FloorCalibration {
  RangeBias bias;
  double sigma_offset = 0, sigma_edge = 0;  // m, 1 sigma, counting one frame's pixels as one observation
  double tilt_deg = 0;                      // floor's tilt against `up`
  double rms = 0;                           // m, floor residual after the fit
  std::size_t pixels = 0;                   // floor pixels in the final fit
  std::size_t frames = 0;                   // frames that saw the floor
  // Per recording frame: how far (m, along `up`) its pose puts the floor above the median floor, which is its own
  // height error, since the floor does not move; 0 for a frame that saw too little floor.
  std::vector<double> frame_height_error;
};

// Estimates the bias from the recording itself: the floor is flat, and the same floor seen at different ray
// angles and incidences only lines up once the right bias is taken off every range. The floor is the height
// band, at least 1 m below the headset's median height, holding the most pixels. Throws Error with what is
// missing when no floor is seen, it is seen from too few angles to tell the two terms apart, or it is tilted.
FloorCalibration calibrate_on_floor(const DepthSequence& seq, const FloorCalibrationOptions& options, int threads);

}  // namespace cellmap::mapping
