#include "depth_folder_reader.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cellmap/error.hpp"
#include "frame_store.hpp"
#include "pose_files.hpp"
#include "ray_tables.hpp"

namespace cellmap::mapping {

PinholeIntrinsics read_open3d_intrinsics(const std::filesystem::path& file) {
  const std::string what = file.string();
  std::ifstream in(file);
  if (!in) throw Error(what + ": cannot open");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: not JSON: {}", what, e.what()));
  }
  // get<int>() casts a JSON float such as 1e30 to int, which is undefined (fuzz_pinhole_json): a size must be a
  // whole number that fits before it is converted.
  const auto size = [&](const char* key) {
    const auto& v = j.at(key);
    if (!v.is_number_integer() || v.get<std::int64_t>() > (1 << 20))
      throw Error(fmt::format("{}: {} must be a whole number of pixels, got {}", what, key, v.dump()));
    return static_cast<int>(v.get<std::int64_t>());
  };
  PinholeIntrinsics k;
  try {
    k.width = size("width");
    k.height = size("height");
    const auto m = j.at("intrinsic_matrix").get<std::vector<double>>();
    if (m.size() != 9) throw Error(fmt::format("{}: intrinsic_matrix has {} values, expected 9", what, m.size()));
    k.camera = {m[0], m[4], m[6], m[7]};
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: {}", what, e.what()));
  }
  if (k.width <= 0 || k.height <= 0 || !(k.camera.fx > 0) || !(k.camera.fy > 0))
    throw Error(fmt::format("{}: implausible intrinsics {}x{}, fx {}, fy {}", what, k.width, k.height, k.camera.fx,
                            k.camera.fy));
  return k;
}

namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

std::shared_ptr<DepthSequence> read_depth_folder(const DepthFolderOptions& o) {
  namespace fs = std::filesystem;
  auto store = std::make_shared<FrameStore>();
  std::vector<Eigen::Isometry3d> poses;
  std::error_code ec;
  if (o.trajectory) {
    fs::path dir = o.folder;
    if (fs::is_directory(o.folder / "depth", ec)) dir = o.folder / "depth";
    std::vector<fs::path> images;
    for (const auto& n : list_folder(dir))
      if (ends_with(n, ".png")) images.push_back(dir / n);
    if (images.empty()) throw Error(dir.string() + ": no .png depth images");
    const auto log = read_redwood_log(*o.trajectory, o.trajectory->string());
    std::vector<const LogPose*> of_image(images.size(), nullptr);
    for (const auto& e : log) {
      if (e.frame < 0 || static_cast<std::size_t>(e.frame) >= images.size())
        throw Error(fmt::format("{}: line {}: entry for frame {}, but {} has {} images", o.trajectory->string(),
                                e.line, e.frame, dir.string(), images.size()));
      of_image[e.frame] = &e;
    }
    for (std::size_t i = 0; i < images.size(); ++i) {
      if (!of_image[i])
        throw Error(fmt::format("{}: no pose for frame {} ({})", o.trajectory->string(), i, images[i].string()));
      store->items.push_back({images[i], {}, static_cast<std::int64_t>(i)});
      poses.push_back(of_image[i]->pose);
    }
  } else {
    std::int64_t i = 0;
    for (const auto& n : list_folder(o.folder)) {
      if (!ends_with(n, ".depth.png")) continue;
      const fs::path pose_file = o.folder / (n.substr(0, n.size() - 10) + ".pose.txt");
      if (!fs::is_regular_file(pose_file, ec))
        throw Error(fmt::format("{}: no pose for frame {}: {} is missing", (o.folder / n).string(), i,
                                pose_file.filename().string()));
      poses.push_back(read_matrix_file(pose_file, fmt::format("{} (frame {})", pose_file.string(), i)));
      store->items.push_back({o.folder / n, {}, i++});
    }
    if (store->items.empty())
      throw Error(o.folder.string() + ": no *.depth.png frames (7-Scenes layout); set trajectory for Redwood");
  }

  Pinhole camera = o.camera;
  store->size = png_size(store->items.front().depth, store->items.front().depth.string());
  if (o.intrinsics) {
    const auto k = read_open3d_intrinsics(*o.intrinsics);
    if (k.width != store->size.width || k.height != store->size.height)
      throw Error(fmt::format("{}: intrinsics are for {}x{}, the images are {}x{}", o.intrinsics->string(), k.width,
                              k.height, store->size.width, store->size.height));
    camera = k.camera;
  }
  auto seq = std::make_shared<DepthSequence>();
  seq->width = store->size.width;
  seq->height = store->size.height;
  seq->rays = pinhole_rays(seq->width, seq->height, camera);
  seq->depth_scale = o.depth_scale;
  seq->scale_check = "is depth_scale right (metres per depth unit)?";
  seq->range_along_ray = false;
  for (std::size_t i = 0; i < store->items.size(); ++i) {
    DepthSequence::Frame f;
    f.timestamp = store->items[i].timestamp;
    f.camera_to_world = poses[i];
    f.source = store->label(i, store->items[i].depth);
    seq->frames.push_back(f);
  }
  attach_store(*seq, store);
  return seq;
}

}  // namespace cellmap::mapping
