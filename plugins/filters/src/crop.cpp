#include "crop.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace cellmap::filters {

bool inside(const CropRegion& r, const Eigen::Vector3f& pf) {
  const Eigen::Vector3d p = pf.cast<double>();
  switch (r.shape) {
    case CropShape::Box: return (p.array() >= r.min.array()).all() && (p.array() <= r.max.array()).all();
    case CropShape::Sphere: return (p - r.center).squaredNorm() <= r.radius * r.radius;
    case CropShape::HalfSpace: return r.plane.head<3>().dot(p) + r.plane[3] <= 0;
  }
  return false;
}

std::vector<std::uint8_t> crop_keep(const std::vector<Eigen::Vector3f>& points, const CropRegion& r, int threads) {
  std::vector<std::uint8_t> keep(points.size());
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static)
  for (std::size_t i = 0; i < points.size(); ++i) keep[i] = inside(r, points[i]) == r.keep_inside;
  return keep;
}

}  // namespace cellmap::filters
