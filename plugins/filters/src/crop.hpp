#pragma once
#include <cstdint>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

enum class CropShape { Box, Sphere, HalfSpace };

struct CropRegion {
  CropShape shape = CropShape::Box;
  Eigen::Vector3d min{-1, -1, -1}, max{1, 1, 1};  // box, m
  Eigen::Vector3d center{0, 0, 0};                // sphere, m
  double radius = 1;                              // sphere, m
  Eigen::Vector4d plane{0, 0, 1, 0};              // half-space a x + b y + c z + d <= 0 is inside
  bool keep_inside = true;
};

// Inside is closed: a point on the boundary is inside.
bool inside(const CropRegion& r, const Eigen::Vector3f& p);
std::vector<std::uint8_t> crop_keep(const std::vector<Eigen::Vector3f>& points, const CropRegion& r, int threads = 1);

}  // namespace cellmap::filters
