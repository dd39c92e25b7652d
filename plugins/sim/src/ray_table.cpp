#include "ray_table.hpp"

#include <algorithm>
#include <cmath>

#include "cellmap/kit/hl2ss_calibration.hpp"

namespace cellmap::sim {
namespace {

void finish(RayTable& t) {
  t.max_angle = 0;
  for (const auto& r : t.rays)
    if (r.squaredNorm() > 0) t.max_angle = std::max(t.max_angle, double(std::acos(std::clamp(r.z(), -1.0f, 1.0f))));
}

}  // namespace

RayTable load_ray_table(const std::filesystem::path& folder) {
  RayTable t;
  auto c = kit::read_hl2ss_calibration(folder, t.width, t.height, true);
  t.rays = std::move(c.rays);
  t.rig_to_camera = c.rig_to_camera;
  finish(t);
  return t;
}

RayTable pinhole_ray_table() {
  RayTable t;
  t.rays.resize(std::size_t(t.width) * t.height);
  for (int v = 0; v < t.height; ++v)
    for (int u = 0; u < t.width; ++u)
      t.rays[std::size_t(v) * t.width + u] =
          Eigen::Vector3f((u + 0.5f - 163.84f) / 174.31f, (v + 0.5f - 171.14f) / 181.17f, 1.0f).normalized();
  finish(t);
  return t;
}

}  // namespace cellmap::sim
