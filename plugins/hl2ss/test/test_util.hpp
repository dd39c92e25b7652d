#pragma once
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "cellmap/error.hpp"
#include "longthrow.hpp"

namespace cellmap::hl2ss::test {

inline std::filesystem::path source_dir() {
  const char* e = std::getenv("CELLMAP_SOURCE_DIR");
  return e ? std::filesystem::path(e) : std::filesystem::current_path();
}
inline std::filesystem::path device_calibration() {
  return source_dir() / "tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow";
}
// The message of the cellmap::Error `f` throws; "" when it throws nothing.
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("cellmap-hl2ss-test-" + name);
  std::filesystem::remove_all(d);
  return d;
}

// A frame whose every field differs from frame to frame: depth, brightness, ticks and a rigid pose.
inline Frame test_frame(std::size_t i) {
  Frame f;
  f.timestamp = 10'000'000 + 2'000'000 * i;
  f.sensor_ticks = 77 + i;
  f.depth.resize(kPixels);
  f.brightness.resize(kPixels);
  for (std::size_t k = 0; k < kPixels; ++k) {
    f.depth[k] = static_cast<std::uint16_t>(1000 + (k * 7 + i * 131) % 3000);
    f.brightness[k] = static_cast<std::uint16_t>((k * 2654435761u + i) >> 7);
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.rotate(Eigen::AngleAxisd(0.05 * static_cast<double>(i), Eigen::Vector3d::UnitY()));
  pose.translation() = Eigen::Vector3d(0.1 * static_cast<double>(i), 1.6, -0.3);
  f.pose_stored = stored_pose(pose);
  return f;
}

}  // namespace cellmap::hl2ss::test
