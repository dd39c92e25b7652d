#include "cellmap/kit/hl2ss_calibration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::kit {
namespace {

std::vector<float> read_floats(const std::filesystem::path& file, std::size_t expect, const std::string& layout) {
  const std::string what = file.string();
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) throw Error(what + ": cannot open");
  const auto bytes = static_cast<std::size_t>(in.tellg());
  if (bytes != expect * sizeof(float))
    throw Error(fmt::format("{}: {} bytes, expected {} ({})", what, bytes, expect * sizeof(float), layout));
  std::vector<float> v(expect);
  in.seekg(0);
  if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(bytes)))
    throw Error(what + ": read failed");
  return v;
}

// NaN marks a pixel outside the lens's field; a table without one valid ray would map nothing, silently.
void require_a_ray(const std::vector<float>& xy, int width, int height, const std::string& what) {
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2)
    if (std::isfinite(xy[i]) && std::isfinite(xy[i + 1])) return;
  throw Error(fmt::format("{}: no pixel has a ray (all {} entries of the {}x{} table are NaN or infinite): not a "
                          "calibration of this camera",
                          what, xy.size() / 2, width, height));
}

}  // namespace

Hl2ssCalibration hl2ss_calibration_from(int width, int height, const std::vector<float>& xy,
                                        std::optional<float> scale, const std::string& scale_what,
                                        const std::optional<std::array<float, 16>>& extrinsics,
                                        const std::string& extrinsics_what) {
  Hl2ssCalibration c;
  c.width = width;
  c.height = height;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  if (xy.size() != 2 * n) throw Error(fmt::format("uv2xy: {} floats, expected {}", xy.size(), 2 * n));
  require_a_ray(xy, width, height, "uv2xy");
  c.rays.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3f r(xy[2 * i], xy[2 * i + 1], 1.0f);
    c.rays[i] = r.allFinite() ? Eigen::Vector3f(r.normalized()) : Eigen::Vector3f::Zero();
  }
  if (scale) {
    if (!(*scale > 0) || !std::isfinite(*scale))
      throw Error(fmt::format("{}: depth scale {} is not positive", scale_what, *scale));
    c.has_scale = true;
    c.depth_scale = 1.0 / *scale;
  }
  if (extrinsics) {
    Eigen::Matrix4d stored;
    for (int k = 0; k < 16; ++k) stored(k / 4, k % 4) = (*extrinsics)[k];
    c.has_extrinsics = true;
    c.rig_to_camera = checked_rigid(stored.transpose(), extrinsics_what);
  }
  return c;
}

Hl2ssCalibration read_hl2ss_calibration(const std::filesystem::path& folder, int width, int height,
                                        bool optional_extras) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto xy = read_floats(folder / "uv2xy.bin", 2 * n, fmt::format("{}x{}x2 float32", height, width));
  require_a_ray(xy, width, height, (folder / "uv2xy.bin").string());
  const auto scale_file = folder / "scale.bin";
  std::optional<float> scale;
  if (!optional_extras || std::filesystem::exists(scale_file)) scale = read_floats(scale_file, 1, "one float32")[0];
  const auto extrinsics_file = folder / "extrinsics.bin";
  std::optional<std::array<float, 16>> extrinsics;
  if (!optional_extras || std::filesystem::exists(extrinsics_file)) {
    const auto e = read_floats(extrinsics_file, 16, "4x4 float32");
    extrinsics.emplace();
    std::copy(e.begin(), e.end(), extrinsics->begin());
  }
  return hl2ss_calibration_from(width, height, xy, scale, scale_file.string(), extrinsics, extrinsics_file.string());
}

}  // namespace cellmap::kit
