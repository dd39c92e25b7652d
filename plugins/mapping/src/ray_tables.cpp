#include "ray_tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"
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

Hl2ssCalibration read_hl2ss_calibration(const std::filesystem::path& folder, int width, int height) {
  Hl2ssCalibration c;
  c.width = width;
  c.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto xy = read_floats(folder / "uv2xy.bin", (folder / "uv2xy.bin").string(), 2 * n,
                              fmt::format("{}x{}x2 float32", height, width));
  c.rays.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f r(xy[2 * i], xy[2 * i + 1], 1.0f);
    c.rays[i] = r.allFinite() ? Eigen::Vector3f(r.normalized()) : Eigen::Vector3f::Zero();
  }
  const auto scale = read_floats(folder / "scale.bin", (folder / "scale.bin").string(), 1, "one float32");
  if (!(scale[0] > 0) || !std::isfinite(scale[0]))
    throw Error(fmt::format("{}: depth scale {} is not positive", (folder / "scale.bin").string(), scale[0]));
  c.depth_scale = 1.0 / scale[0];
  const auto e = read_floats(folder / "extrinsics.bin", (folder / "extrinsics.bin").string(), 16, "4x4 float32");
  Eigen::Matrix4d stored;
  for (int k = 0; k < 16; ++k) stored(k / 4, k % 4) = e[k];
  c.rig_to_camera = checked_rigid(stored.transpose(), (folder / "extrinsics.bin").string());
  return c;
}

}  // namespace cellmap::mapping
