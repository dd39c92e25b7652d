#include "ray_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "cellmap/error.hpp"
#include "image_io.hpp"

namespace cellmap::mapping {

std::vector<Eigen::Vector3f> pinhole_rays(int width, int height, const Pinhole& k) {
  std::vector<Eigen::Vector3f> rays(static_cast<std::size_t>(width) * height);
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u)
      rays[static_cast<std::size_t>(v) * width + u] =
          Eigen::Vector3f(static_cast<float>((u - k.cx) / k.fx), static_cast<float>((v - k.cy) / k.fy), 1.0f);
  return rays;
}

namespace {

std::vector<float> read_floats(const std::filesystem::path& file, const std::string& what, std::size_t expect,
                               const std::string& layout) {
  const auto bytes = read_file_bytes(file, what);
  if (bytes.size() != expect * sizeof(float))
    throw Error(fmt::format("{}: {} bytes, expected {} ({})", what, bytes.size(), expect * sizeof(float), layout));
  std::vector<float> v(expect);
  std::memcpy(v.data(), bytes.data(), bytes.size());
  return v;
}

}  // namespace

std::vector<Eigen::Vector3f> read_lut(const std::filesystem::path& file, const std::string& what, int width,
                                      int height) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto f = read_floats(file, what, n * 3, fmt::format("{}x{} float32 x,y,z rays", width, height));
  std::vector<Eigen::Vector3f> rays(n, Eigen::Vector3f::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f r(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
    // All zeros is the table's "this pixel has no ray"; anything else must be a unit vector. A NaN or a scaled
    // ray is a corrupt calibration, and fusing through it would put points at the wrong range.
    if (r.isZero(0.0f)) continue;
    const float len = r.norm();
    if (!r.allFinite() || std::abs(len - 1.0f) > 1e-3f)
      throw Error(fmt::format("{}: pixel ({}, {}): ray ({}, {}, {}) is {}", what, i % width, i / width, r.x(), r.y(),
                              r.z(), r.allFinite() ? fmt::format("not a unit vector (length {:.6g})", len)
                                                   : std::string("not finite")));
    rays[i] = r.z() != 0.0f ? r : Eigen::Vector3f::Zero();
  }
  return rays;
}

void write_lut(const std::filesystem::path& file, const std::vector<Eigen::Vector3f>& rays) {
  std::ofstream out(file, std::ios::binary);
  for (const auto& r : rays) out.write(reinterpret_cast<const char*>(r.data()), 3 * sizeof(float));
  if (!out) throw Error(file.string() + ": write failed");
}

}  // namespace cellmap::mapping
