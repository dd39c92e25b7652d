#include "stream_recorder.hpp"

#include <fstream>
#include <memory>

#include "cellmap/error.hpp"
#include "cellmap/kit/image_io.hpp"
#include "cellmap/kit/stream_recorder.hpp"
#include "cellmap/kit/tar.hpp"

namespace cellmap::sim {
namespace fs = std::filesystem;

namespace {
void write_file(const fs::path& p, const void* data, std::size_t size) {
  std::ofstream out(p, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw Error(p.string() + ": cannot write");
}
void write_file(const fs::path& p, const std::string& data) { write_file(p, data.data(), data.size()); }
}  // namespace

void write_recording(const fs::path& dir, const RayTable& rays, const std::vector<RecordingFrame>& frames,
                     RecordingLayout layout) {
  using Layout = kit::StreamRecorderLayout;
  const Layout files{dir, Layout::kLongThrow};
  fs::create_directories(dir);
  write_file(files.lut(), kit::stream_recorder_lut_bytes(rays.rays));
  write_file(files.extrinsics(), kit::stream_recorder_matrix(rays.rig_to_camera.matrix()) + "\n");
  std::string poses;
  for (const auto& f : frames) poses += kit::stream_recorder_pose_line(f.ticks, f.rig_to_world.matrix());
  write_file(files.rig2world(), poses);

  const bool folder = layout != RecordingLayout::Tar, tar = layout != RecordingLayout::Folder;
  if (folder) fs::create_directories(files.frames_folder());
  std::unique_ptr<kit::TarWriter> tw;
  if (tar) tw = std::make_unique<kit::TarWriter>(files.tar());
  for (const auto& f : frames) {
    // The device writes the brightness image first, then the depth image.
    const auto ab = kit::encode_pgm16(rays.width, rays.height, f.images->ab);
    const auto depth = kit::encode_pgm16(rays.width, rays.height, f.images->depth);
    const std::string ab_name = Layout::brightness_name(f.ticks), depth_name = Layout::depth_name(f.ticks);
    if (folder) {
      write_file(files.frames_folder() / ab_name, ab.data(), ab.size());
      write_file(files.frames_folder() / depth_name, depth.data(), depth.size());
    }
    if (tw) {
      tw->add(ab_name, ab.data(), ab.size());
      tw->add(depth_name, depth.data(), depth.size());
    }
  }
  if (tw) tw->close();
}

}  // namespace cellmap::sim
