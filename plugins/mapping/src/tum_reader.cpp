#include "tum_reader.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "cellmap/error.hpp"
#include "frame_store.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"
#include "text_lines.hpp"

namespace cellmap::mapping {

namespace {

struct ListedFrame {
  double time;
  std::filesystem::path file;
  std::string where;  // list file and line, for messages
};

std::vector<ListedFrame> list_frames(const TumOptions& o) {
  namespace fs = std::filesystem;
  std::vector<ListedFrame> out;
  const fs::path list = o.folder / o.depth_list;
  std::error_code ec;
  if (fs::is_regular_file(list, ec)) {
    for (const auto& l : read_text_lines(list, list.string())) {
      const std::string where = fmt::format("{}: line {}", list.string(), l.number);
      const auto f = split_fields(l.text);
      if (f.size() != 2) throw Error(fmt::format("{}: expected 'timestamp filename', got {} values", where, f.size()));
      fs::path file = f[1];
      if (file.is_relative()) file = o.folder / file;
      out.push_back({parse_real(f[0], where), file, where});
    }
    if (out.empty()) throw Error(list.string() + ": lists no frames");
    return out;
  }
  const fs::path dir = o.folder / "depth";
  if (!fs::is_directory(dir, ec))
    throw Error(fmt::format("{}: neither {} nor a depth/ folder", o.folder.string(), o.depth_list));
  for (const auto& name : list_folder(dir)) {
    if (name.size() < 5 || name.compare(name.size() - 4, 4, ".png") != 0) continue;
    const std::string stem = name.substr(0, name.size() - 4);
    char* end = nullptr;
    const double t = std::strtod(stem.c_str(), &end);
    if (*end != '\0' || !std::isfinite(t)) continue;
    out.push_back({t, dir / name, (dir / name).string()});
  }
  if (out.empty()) throw Error(dir.string() + ": no <timestamp>.png depth images");
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return out;
}

}  // namespace

std::shared_ptr<DepthSequence> read_tum(const TumOptions& o) {
  const auto listed = list_frames(o);
  const std::filesystem::path gt_file = o.folder / o.groundtruth;
  const auto poses = read_tum_trajectory(gt_file, gt_file.string());
  std::vector<double> keys;
  for (const auto& p : poses) keys.push_back(p.time);

  auto store = std::make_shared<FrameStore>();
  store->size = png_size(listed.front().file, listed.front().file.string());
  auto seq = std::make_shared<DepthSequence>();
  seq->width = store->size.width;
  seq->height = store->size.height;
  seq->rays = pinhole_rays(seq->width, seq->height, o.camera);
  seq->depth_scale = o.depth_scale;
  seq->scale_check = "is depth_scale right (metres per depth unit)?";
  seq->range_along_ray = false;
  for (const auto& f : listed) {
    FrameStore::Item item;
    item.timestamp = std::llround(f.time * 1e6);
    item.depth = f.file;
    store->items.push_back(item);
    DepthSequence::Frame frame;
    frame.timestamp = item.timestamp;
    frame.source = store->label(store->items.size() - 1, item.depth);
    double gap = 0;
    const long i = nearest_within(keys, f.time, o.tolerance, gap);
    if (i < 0)
      throw Error(fmt::format("{}: no pose for {} (listed at {}) within {} s (nearest is {:.4f} s away)",
                              gt_file.string(), frame.source, f.where, o.tolerance, gap));
    frame.camera_to_world = poses[static_cast<std::size_t>(i)].pose;
    seq->frames.push_back(frame);
  }
  attach_store(*seq, store);
  return seq;
}

}  // namespace cellmap::mapping
