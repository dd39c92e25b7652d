#pragma once
#include <filesystem>
#include <memory>
#include <string>

#include "cellmap/types/depth.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

// A TUM RGB-D sequence folder. Frames come from `depth_list` ("timestamp path" per line, paths relative to the
// folder unless absolute), or, when that file is absent, from `depth/<timestamp>.png`. Each frame takes the pose
// of `groundtruth` nearest in time, which must be within `tolerance` seconds. Frame timestamps are stored in
// microseconds.
struct TumOptions {
  std::filesystem::path folder;
  std::string depth_list = "depth.txt";
  std::string groundtruth = "groundtruth.txt";
  double tolerance = 0.02;
  Pinhole camera;
  double depth_scale = 1.0 / 5000.0;
};

std::shared_ptr<DepthSequence> read_tum(const TumOptions& options);

}  // namespace cellmap::mapping
