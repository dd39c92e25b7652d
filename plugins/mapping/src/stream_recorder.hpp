#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// A HoloLens2ForCV StreamRecorder recording folder: `<sensor>.tar` (or its extracted folder `<sensor>/`) of
// `<timestamp>.pgm` depth and `<timestamp>_ab.pgm` brightness, `<sensor>_lut.bin`, `<sensor>_extrinsics.txt`
// (rig to camera) and `<sensor>_rig2world.txt`. camera_to_world = rig2world(t) * inverse(rig2cam).
struct StreamRecorderOptions {
  std::filesystem::path folder;
  std::string sensor = "Depth Long Throw";
  int width = 320;
  int height = 288;
  std::int64_t pose_tolerance = 0;  // 100 ns ticks; 0: a frame needs a pose at its exact timestamp
};

std::shared_ptr<DepthSequence> read_stream_recorder(const StreamRecorderOptions& options);

}  // namespace cellmap::mapping
