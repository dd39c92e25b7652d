#pragma once
// The points of a cloud that a mask keeps, with their normals and colours, in input order. Shared by the filters
// (crop, outlier removal, NaN drop) and robot.self_filter. Header-only: the kit library links nothing for it.
#include <algorithm>
#include <cstddef>

#include "cellmap/kit/huge_pages.hpp"
#include "cellmap/types/cloud.hpp"

namespace cellmap::kit {

// keep[i] != 0 keeps point i; keep has one entry per point. The output is sized once and written into huge
// pages: a kept cloud is fresh memory, and on 4 KB pages its page faults cost more than the copy (crop of the
// demo's 731k-point map: 17 ms).
template <class Mask>
PointCloud keep_points(const PointCloud& in, const Mask& keep) {
  const auto kept = static_cast<std::size_t>(std::count_if(keep.begin(), keep.end(), [](auto k) { return k != 0; }));
  PointCloud out;
  out.frame = in.frame;
  const auto gather = [&](const auto& from, auto& to) {
    resize_huge(to, kept);
    for (std::size_t i = 0, k = 0; i < keep.size(); ++i)
      if (keep[i]) to[k++] = from[i];
  };
  gather(in.points, out.points);
  if (in.has_normals()) gather(in.normals, out.normals);
  if (in.has_colors()) gather(in.colors, out.colors);
  return out;
}

}  // namespace cellmap::kit
