#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ray_table.hpp"
#include "render.hpp"

namespace cellmap::sim {

// What HoloLens2ForCV's StreamRecorder writes for the long-throw camera (RMCameraReader.cpp):
// `Depth Long Throw.tar` of `<ticks>.pgm` / `<ticks>_ab.pgm` (P5, 16-bit big-endian, depth in mm along the ray,
// 0 invalid), `Depth Long Throw_lut.bin` (W*H float32 x,y,z unit rays, row-major), `Depth Long Throw_extrinsics.txt`
// (16 comma-separated values, rig to camera, column-vector matrix row by row) and `Depth Long Throw_rig2world.txt`
// (one line per frame: ticks, then 16 comma-separated values). Ticks are 100 ns units.
// Folder layout is what StreamRecorderConverter's process_all.py leaves after extracting the tar.
enum class RecordingLayout { Folder, Tar, Both };

inline const char* kSensorName = "Depth Long Throw";

std::string pgm16(const std::vector<std::uint16_t>& pixels, int width, int height);
std::string lut_bytes(const RayTable& rays);
std::string matrix_csv(const Eigen::Matrix4d& m);

struct RecordingFrame {
  std::int64_t ticks = 0;
  Eigen::Isometry3d rig_to_world = Eigen::Isometry3d::Identity();
  const FrameImages* images = nullptr;
};

void write_recording(const std::filesystem::path& dir, const RayTable& rays, const std::vector<RecordingFrame>& frames,
                     RecordingLayout layout);

// A minimal POSIX ustar archive writer, as the device's Io::Tarball writes (flat member names).
class TarWriter {
 public:
  explicit TarWriter(const std::filesystem::path& file);
  void add(const std::string& name, const std::string& data);
  void close();
  ~TarWriter();

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path path_;
};

}  // namespace cellmap::sim
