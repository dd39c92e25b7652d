#include "merge.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

PointCloud merge_clouds(const std::vector<std::shared_ptr<const PointCloud>>& parts) {
  if (parts.empty()) throw Error("input 'clouds' has no cloud wired");
  PointCloud out;
  out.frame = parts[0]->frame;
  bool normals = true, colors = true;
  std::size_t total = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (parts[i]->frame != out.frame)
      throw Error(fmt::format("input 'clouds': cloud {} is in frame '{}', cloud 0 in '{}'", i, parts[i]->frame, out.frame));
    normals = normals && parts[i]->has_normals();
    colors = colors && parts[i]->has_colors();
    total += parts[i]->size();
  }
  out.points.reserve(total);
  for (const auto& p : parts) {
    out.points.insert(out.points.end(), p->points.begin(), p->points.end());
    if (normals) out.normals.insert(out.normals.end(), p->normals.begin(), p->normals.end());
    if (colors) out.colors.insert(out.colors.end(), p->colors.begin(), p->colors.end());
  }
  return out;
}

}  // namespace cellmap::filters
