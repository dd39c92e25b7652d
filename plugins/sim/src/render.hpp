#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <vector>

#include "bvh.hpp"
#include "ray_table.hpp"
#include "sensor_bias.hpp"

namespace cellmap::sim {

// The long-throw depth camera's errors, after the paper's Tables I and II and its Fig. 2.
struct NoiseParams {
  bool enabled = true;
  double range_std = 0.0025;     // m: frame-to-frame fluctuation (Table I: 1-3 mm)
  BiasParams bias;               // the systematic range error's form (radial: Tables I-II's 5 mm + 30 mm at the edge)
  double flying_start = 3.3;     // m: range beyond which flying pixels appear (Fig. 2)
  double flying_rate = 0.5;      // fraction of pixels per metre beyond flying_start that fly
  double flying_std = 0.15;      // m: how far a flying pixel's range strays
  double edge_flying = 0.15;     // probability that a pixel at a depth jump mixes both surfaces
  double dropout = 0.002;        // fraction of pixels lost at random
  double grazing_deg = 85;       // incidence beyond which no return comes back
  double min_range = 0.2, max_range = 4.0;  // m
};

struct FrameImages {
  std::vector<std::uint16_t> depth;  // mm along the ray, 0 invalid
  std::vector<std::uint16_t> ab;     // active brightness
  std::size_t flying = 0;            // pixels displaced by the flying-pixel model
};

// Renders one frame seen from `camera_to_cell`; deterministic in (seed, frame). `bias`: built from `noise.bias`
// once per session (the second form builds it per call).
FrameImages render_frame(const Bvh& bvh, const RayTable& rays, const Eigen::Isometry3d& camera_to_cell,
                         const NoiseParams& noise, const SensorBias& bias, std::uint64_t seed, std::uint64_t frame);
FrameImages render_frame(const Bvh& bvh, const RayTable& rays, const Eigen::Isometry3d& camera_to_cell,
                         const NoiseParams& noise, std::uint64_t seed, std::uint64_t frame);

// The range a noise-free pixel would report, in metres (0 when it misses); for tests.
double true_range(const Bvh& bvh, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, double max_range);

}  // namespace cellmap::sim
