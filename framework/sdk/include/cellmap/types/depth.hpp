#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

// Pixels of one depth frame, loaded on demand so a long recording never sits in memory whole.
struct DepthImage {
  std::vector<std::uint16_t> depth;       // width*height, row-major, 0 = invalid
  std::vector<std::uint16_t> brightness;  // empty, or width*height active brightness
};

// A depth recording: one ray per pixel, one pose per frame.
// The camera-frame point of pixel i is depth[i] * depth_scale * rays[i]. For a range sensor (HoloLens long
// throw) the rays are unit vectors; for a pinhole z-depth camera each ray has z = 1. A zero ray marks a pixel
// that never measures.
struct DepthSequence final : Data {
  CELLMAP_DATA_TYPE("depth_sequence")

  struct Frame {
    std::int64_t timestamp = 0;  // as the recording stores it (HoloLens: 100 ns ticks)
    Eigen::Isometry3d camera_to_world = Eigen::Isometry3d::Identity();
    std::string source;  // file (and member) it comes from, for error messages
  };

  int width = 0;
  int height = 0;
  std::vector<Eigen::Vector3f> rays;
  double depth_scale = 0.001;    // metres per depth unit
  // What to check when no range fits a fuser's cut-offs, naming where depth_scale came from ("is
  // .../scale.bin in millimetres?"); empty: a generic question.
  std::string scale_check;
  bool range_along_ray = true;   // false: depth is z in the camera frame
  std::vector<Frame> frames;
  std::string frame = "world";
  // Fills `out` with frame `index`; throws Error naming the file and frame when it is corrupt. Thread-safe.
  std::function<void(std::size_t index, DepthImage& out)> load;

  std::size_t bytes() const override;
  std::string summary() const override;
};

}  // namespace cellmap
