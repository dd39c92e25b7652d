#include "recording_writer.hpp"

#include <fmt/format.h>

#include <cstring>
#include <fstream>

#include "cellmap/kit/image_io.hpp"

namespace cellmap::hl2ss {
namespace fs = std::filesystem;
namespace {

const std::string kSensor = "Depth Long Throw";

// Whole or not at all: written beside its place, then renamed.
void write_atomically(const fs::path& file, const void* data, std::size_t n) {
  const fs::path tmp = file.parent_path() / ("." + file.filename().string() + ".tmp");
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
    if (!out.flush()) throw Error(tmp.string() + ": cannot write");
  }
  fs::rename(tmp, file);
}

std::string csv(const Eigen::Matrix4d& m) {
  std::string s;
  for (int k = 0; k < 16; ++k) s += fmt::format("{}{:.9g}", k ? "," : "", m(k / 4, k % 4));
  return s;
}

}  // namespace

void RecordingWriter::refuse_existing(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_empty(folder, ec))
    throw Error(folder.string() + ": exists and is not empty (a capture never writes over a recording)");
}

RecordingWriter::RecordingWriter(const fs::path& folder, const kit::Hl2ssCalibration& cal)
    : folder_(folder), frames_(folder / kSensor) {
  refuse_existing(folder);
  fs::create_directories(frames_);
  std::vector<float> lut(3 * cal.rays.size());
  std::memcpy(lut.data(), cal.rays.data(), lut.size() * sizeof(float));
  write_atomically(folder / (kSensor + "_lut.bin"), lut.data(), lut.size() * sizeof(float));
  const std::string ext = csv(cal.rig_to_camera.matrix()) + "\n";
  write_atomically(folder / (kSensor + "_extrinsics.txt"), ext.data(), ext.size());
  const fs::path poses = folder / (kSensor + "_rig2world.txt");
  poses_ = std::fopen(poses.c_str(), "ab");
  if (!poses_) throw Error(poses.string() + ": cannot write");
}

RecordingWriter::~RecordingWriter() {
  if (poses_) std::fclose(poses_);
}

void RecordingWriter::add(const Frame& f) {
  const std::string line = fmt::format("{},{}\n", f.timestamp, csv(rig_to_world(f.pose_stored).matrix()));
  if (std::fwrite(line.data(), 1, line.size(), poses_) != line.size() || std::fflush(poses_) != 0)
    throw Error((folder_ / (kSensor + "_rig2world.txt")).string() + ": cannot write");
  const auto ab = kit::encode_pgm16(kWidth, kHeight, f.brightness);
  write_atomically(frames_ / fmt::format("{}_ab.pgm", f.timestamp), ab.data(), ab.size());
  const auto depth = kit::encode_pgm16(kWidth, kHeight, f.depth);
  write_atomically(frames_ / fmt::format("{}.pgm", f.timestamp), depth.data(), depth.size());
}

}  // namespace cellmap::hl2ss
