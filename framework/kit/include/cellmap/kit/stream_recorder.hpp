#pragma once
// HoloLens2ForCV's StreamRecorder layout of one depth sensor (its RMCameraReader.cpp), the one description its
// reader (mapping.read_stream_recorder) and its writers (sim.cell's recordings, hl2ss's captures) share:
//   <sensor>.tar              the frames as the device writes them (a ustar archive, flat member names), or
//   <sensor>/                 the same frames as StreamRecorderConverter's process_all.py extracts them;
//   <ticks>.pgm               depth, P5 16-bit big-endian, millimetres along the pixel's ray, 0 invalid;
//   <ticks>_ab.pgm            active brightness, the same form (the device writes it before the depth image);
//   <sensor>_lut.bin          width*height float32 x, y, z unit rays in the camera frame, row-major;
//   <sensor>_extrinsics.txt   rig to camera: 16 comma-separated values, the column-vector matrix row by row;
//   <sensor>_rig2world.txt    one line per frame: ticks, then the 16 values of rig to world, comma-separated.
// Ticks are 100 ns units. camera_to_world = rig2world(ticks) * inverse(rig2cam).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::kit {

struct StreamRecorderLayout {
  static constexpr const char* kLongThrow = "Depth Long Throw";  // the long-throw sensor's name (file prefix)
  static constexpr int kWidth = 320, kHeight = 288;                // the long-throw images
  static constexpr double kDepthScale = 0.001;                     // metres per depth unit
  static constexpr const char* kBrightnessSuffix = "_ab";          // <ticks>_ab.pgm

  std::filesystem::path folder;
  std::string sensor = kLongThrow;

  std::filesystem::path tar() const { return folder / (sensor + ".tar"); }
  std::filesystem::path frames_folder() const { return folder / sensor; }
  std::filesystem::path lut() const { return folder / (sensor + "_lut.bin"); }
  std::filesystem::path extrinsics() const { return folder / (sensor + "_extrinsics.txt"); }
  std::filesystem::path rig2world() const { return folder / (sensor + "_rig2world.txt"); }

  // Member (or file) names of a frame's images.
  static std::string depth_name(std::int64_t ticks) { return std::to_string(ticks) + ".pgm"; }
  static std::string brightness_name(std::int64_t ticks) {
    return std::to_string(ticks) + kBrightnessSuffix + ".pgm";
  }
};

// The 16 values of a 4x4 row by row, comma-separated, each "%.9g" (no newline): the extrinsics file's content.
std::string stream_recorder_matrix(const Eigen::Matrix4d& m);
// One line of the rig2world file, with its newline.
std::string stream_recorder_pose_line(std::int64_t ticks, const Eigen::Matrix4d& rig_to_world);

// The lut file's bytes, and the file read back: Error naming `what` for a file of the wrong size and, naming the
// pixel, for a ray that is neither zero nor a finite unit vector (within 1e-3). The zero ray, and a unit ray with
// z = 0, are a pixel that never measures (returned as the zero ray).
std::string stream_recorder_lut_bytes(const std::vector<Eigen::Vector3f>& rays);
void write_stream_recorder_lut(const std::filesystem::path& file, const std::vector<Eigen::Vector3f>& rays);
std::vector<Eigen::Vector3f> read_stream_recorder_lut(const std::filesystem::path& file, const std::string& what,
                                                      int width, int height);

}  // namespace cellmap::kit
