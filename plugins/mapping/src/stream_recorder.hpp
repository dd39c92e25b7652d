#pragma once
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "cellmap/kit/stream_recorder.hpp"
#include "cellmap/types/depth.hpp"

namespace cellmap::mapping {

// A HoloLens2ForCV StreamRecorder recording folder, in the layout of cellmap/kit/stream_recorder.hpp.
struct StreamRecorderOptions {
  std::filesystem::path folder;
  std::string sensor = kit::StreamRecorderLayout::kLongThrow;
  int width = kit::StreamRecorderLayout::kWidth;
  int height = kit::StreamRecorderLayout::kHeight;
  std::int64_t pose_tolerance = 0;  // 100 ns ticks; 0: a frame needs a pose at its exact timestamp
};

std::shared_ptr<DepthSequence> read_stream_recorder(const StreamRecorderOptions& options);

}  // namespace cellmap::mapping
