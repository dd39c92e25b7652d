#include "cellmap/kit/stream_recorder.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "cellmap/error.hpp"
#include "cellmap/kit/image_io.hpp"

namespace cellmap::kit {

std::string stream_recorder_matrix(const Eigen::Matrix4d& m) {
  std::string s;
  char buf[40];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buf, sizeof buf, "%.9g", m(r, c));
      if (!s.empty()) s += ',';
      s += buf;
    }
  return s;
}

std::string stream_recorder_pose_line(std::int64_t ticks, const Eigen::Matrix4d& rig_to_world) {
  return std::to_string(ticks) + "," + stream_recorder_matrix(rig_to_world) + "\n";
}

std::string stream_recorder_lut_bytes(const std::vector<Eigen::Vector3f>& rays) {
  std::string s(rays.size() * 12, '\0');
  for (std::size_t i = 0; i < rays.size(); ++i) std::memcpy(&s[i * 12], rays[i].data(), 12);
  return s;
}

void write_stream_recorder_lut(const std::filesystem::path& file, const std::vector<Eigen::Vector3f>& rays) {
  const std::string bytes = stream_recorder_lut_bytes(rays);
  std::ofstream out(file, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw Error(file.string() + ": write failed");
}

std::vector<Eigen::Vector3f> read_stream_recorder_lut(const std::filesystem::path& file, const std::string& what,
                                                      int width, int height) {
  const std::size_t n = static_cast<std::size_t>(width) * height;
  const auto bytes = read_file_bytes(file, what);
  if (bytes.size() != n * 12)
    throw Error(fmt::format("{}: {} bytes, expected {} ({}x{} float32 x,y,z rays)", what, bytes.size(), n * 12,
                            width, height));
  std::vector<float> f(n * 3);
  std::memcpy(f.data(), bytes.data(), bytes.size());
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

}  // namespace cellmap::kit
