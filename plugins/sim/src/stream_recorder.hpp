#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "ray_table.hpp"
#include "render.hpp"

namespace cellmap::sim {

// A recording in HoloLens2ForCV StreamRecorder's layout (cellmap/kit/stream_recorder.hpp) of the long-throw
// camera: Folder is what StreamRecorderConverter's process_all.py leaves after extracting the tar, Tar what the
// device writes.
enum class RecordingLayout { Folder, Tar, Both };

struct RecordingFrame {
  std::int64_t ticks = 0;
  Eigen::Isometry3d rig_to_world = Eigen::Isometry3d::Identity();
  const FrameImages* images = nullptr;
};

void write_recording(const std::filesystem::path& dir, const RayTable& rays, const std::vector<RecordingFrame>& frames,
                     RecordingLayout layout);

}  // namespace cellmap::sim
