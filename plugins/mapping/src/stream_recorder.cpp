#include "stream_recorder.hpp"

#include <fmt/format.h>

#include <map>

#include "cellmap/error.hpp"
#include "frame_store.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

std::shared_ptr<DepthSequence> read_stream_recorder(const StreamRecorderOptions& o) {
  namespace fs = std::filesystem;
  auto store = std::make_shared<FrameStore>();
  store->size = {o.width, o.height, 0};
  store->sixteen_bit = true;
  const kit::StreamRecorderLayout layout{o.folder, o.sensor};
  const fs::path tar = layout.tar();
  const fs::path dir = layout.frames_folder();
  std::vector<std::string> names;
  std::error_code ec;
  std::string source;
  if (fs::is_regular_file(tar, ec)) {
    store->archive = tar;
    store->members = kit::index_tar(tar);
    for (const auto& m : store->members) names.push_back(m.name);
    source = tar.string();
  } else if (fs::is_directory(dir, ec)) {
    names = list_folder(dir);
    source = dir.string();
  } else {
    throw Error(fmt::format("{}: neither '{}.tar' nor a folder '{}' holds the depth frames", o.folder.string(),
                            o.sensor, o.sensor));
  }
  const auto frames = group_timestamped(names, {".pgm"});
  if (frames.empty()) throw Error(source + ": no <timestamp>.pgm depth frames");

  auto seq = std::make_shared<DepthSequence>();
  seq->width = o.width;
  seq->height = o.height;
  seq->depth_scale = kit::StreamRecorderLayout::kDepthScale;
  seq->range_along_ray = true;
  seq->rays = kit::read_stream_recorder_lut(layout.lut(), layout.lut().string(), o.width, o.height);
  const fs::path ext_file = layout.extrinsics();
  const Eigen::Isometry3d rig_to_cam = read_matrix_file(ext_file, ext_file.string());
  const fs::path pose_file = layout.rig2world();
  const auto poses = read_timed_matrices(pose_file, pose_file.string());
  std::vector<std::int64_t> keys;
  for (const auto& p : poses) keys.push_back(p.timestamp);

  std::map<std::string, long> member_index;
  for (std::size_t i = 0; i < store->members.size(); ++i) member_index[store->members[i].name] = static_cast<long>(i);
  const Eigen::Isometry3d cam_to_rig = rig_to_cam.inverse();
  for (const auto& f : frames) {
    FrameStore::Item item;
    item.timestamp = f.timestamp;
    if (store->archive.empty()) {
      item.depth = dir / f.depth;
      if (!f.brightness.empty()) item.brightness = dir / f.brightness;
    } else {
      item.depth = f.depth;
      item.depth_member = member_index.at(f.depth);
      if (!f.brightness.empty()) {
        item.brightness = f.brightness;
        item.brightness_member = member_index.at(f.brightness);
      }
    }
    store->items.push_back(item);
    const std::size_t index = store->items.size() - 1;
    DepthSequence::Frame frame;
    frame.timestamp = f.timestamp;
    frame.source = store->label(index, item.depth);
    frame.camera_to_world =
        timed_pose(poses, keys, f.timestamp, o.pose_tolerance, pose_file.string(), frame.source) * cam_to_rig;
    seq->frames.push_back(frame);
  }
  attach_store(*seq, store);
  return seq;
}

}  // namespace cellmap::mapping
