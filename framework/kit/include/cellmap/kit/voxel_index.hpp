#pragma once
// The voxel of a coordinate as PCL's VoxelGrid names it, shared by filter.voxel_grid and the depth fuser's
// reduction (mapping.depth_fuser `voxel`), so that a cloud the fuser reduced passes the voxel filter unchanged.
// Header-only: the kit library links nothing for it.
#include <cmath>
#include <cstdint>

namespace cellmap::kit {

// PCL's arithmetic: floor(x * (1/leaf)) in float. Exact enough to name a voxel while |x / leaf| < 2^22; callers
// beyond that use voxel_index_wide. floor() without SSE4.1 is a library call per coordinate: truncation corrected
// by one below zero is the same integer for every float under 2^22 in magnitude.
inline std::int64_t voxel_index(float x, float inv_leaf) {
  const float v = x * inv_leaf;
  const auto t = static_cast<std::int32_t>(v);
  return t - (v < static_cast<float>(t));
}

// Where float would merge neighbouring voxels: the same floor in double.
inline std::int64_t voxel_index_wide(float x, double inv_leaf) {
  return static_cast<std::int64_t>(std::floor(static_cast<double>(x) * inv_leaf));
}

// The largest |x / leaf| for which voxel_index is exact.
constexpr float kVoxelIndexFloatReach = 4194304.0f;

}  // namespace cellmap::kit
