#include "ray_tables.hpp"

namespace cellmap::mapping {

std::vector<Eigen::Vector3f> pinhole_rays(int width, int height, const Pinhole& k) {
  std::vector<Eigen::Vector3f> rays(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      rays[static_cast<std::size_t>(v) * width + u] =
          Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx), static_cast<float>((v - k.cy) / k.fy), 1.0f);
  return rays;
}

}  // namespace cellmap::mapping
