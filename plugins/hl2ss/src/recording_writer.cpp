#include "recording_writer.hpp"

#include <fstream>

#include "cellmap/kit/image_io.hpp"
#include "cellmap/kit/stream_recorder.hpp"

namespace cellmap::hl2ss {
namespace fs = std::filesystem;
namespace {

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

}  // namespace

void RecordingWriter::refuse_existing(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_empty(folder, ec))
    throw Error(folder.string() + ": exists and is not empty (a capture never writes over a recording)");
}

RecordingWriter::RecordingWriter(const fs::path& folder, const kit::Hl2ssCalibration& cal)
    : layout_{folder, kit::StreamRecorderLayout::kLongThrow} {
  refuse_existing(folder);
  fs::create_directories(layout_.frames_folder());
  const std::string lut = kit::stream_recorder_lut_bytes(cal.rays);
  write_atomically(layout_.lut(), lut.data(), lut.size());
  const std::string ext = kit::stream_recorder_matrix(cal.rig_to_camera.matrix()) + "\n";
  write_atomically(layout_.extrinsics(), ext.data(), ext.size());
  const fs::path poses = layout_.rig2world();
  poses_ = std::fopen(poses.c_str(), "ab");
  if (!poses_) throw Error(poses.string() + ": cannot write");
}

RecordingWriter::~RecordingWriter() {
  if (poses_) std::fclose(poses_);
}

void RecordingWriter::add(const Frame& f) {
  using Layout = kit::StreamRecorderLayout;
  const std::string line = kit::stream_recorder_pose_line(f.timestamp, rig_to_world(f.pose_stored).matrix());
  if (std::fwrite(line.data(), 1, line.size(), poses_) != line.size() || std::fflush(poses_) != 0)
    throw Error(layout_.rig2world().string() + ": cannot write");
  const auto ab = kit::encode_pgm16(kWidth, kHeight, f.brightness);
  write_atomically(layout_.frames_folder() / Layout::brightness_name(f.timestamp), ab.data(), ab.size());
  const auto depth = kit::encode_pgm16(kWidth, kHeight, f.depth);
  write_atomically(layout_.frames_folder() / Layout::depth_name(f.timestamp), depth.data(), depth.size());
}

}  // namespace cellmap::hl2ss
