#include "hl2ss_reader.hpp"

#include <fmt/format.h>

#include "cellmap/error.hpp"
#include "frame_store.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

std::shared_ptr<DepthSequence> read_hl2ss(const Hl2ssOptions& o) {
  const Hl2ssCalibration cal = read_hl2ss_calibration(o.calibration, o.width, o.height);
  const auto frames = group_timestamped(list_folder(o.frames), {".png", ".pgm"});
  if (frames.empty()) throw Error(o.frames.string() + ": no <timestamp>.png or <timestamp>.pgm depth frames");
  const auto poses = read_timed_matrices(o.poses, o.poses.string());
  std::vector<std::int64_t> keys;
  for (const auto& p : poses) keys.push_back(p.timestamp);

  auto seq = std::make_shared<DepthSequence>();
  seq->width = cal.width;
  seq->height = cal.height;
  seq->rays = cal.rays;
  seq->depth_scale = cal.depth_scale;
  seq->scale_check =
      fmt::format("is {} in millimetres (1000 depth units per metre)?", (o.calibration / "scale.bin").string());
  seq->range_along_ray = true;
  auto store = std::make_shared<FrameStore>();
  store->size = {cal.width, cal.height};
  const Eigen::Isometry3d cam_to_rig = cal.rig_to_camera.inverse();
  for (const auto& f : frames) {
    FrameStore::Item item;
    item.timestamp = f.timestamp;
    item.depth = o.frames / f.depth;
    if (!f.brightness.empty()) item.brightness = o.frames / f.brightness;
    store->items.push_back(item);
    DepthSequence::Frame frame;
    frame.timestamp = f.timestamp;
    frame.source = store->label(store->items.size() - 1, item.depth);
    frame.camera_to_world =
        timed_pose(poses, keys, f.timestamp, o.pose_tolerance, o.poses.string(), frame.source) * cam_to_rig;
    seq->frames.push_back(frame);
  }
  attach_store(*seq, store);
  return seq;
}

}  // namespace cellmap::mapping
