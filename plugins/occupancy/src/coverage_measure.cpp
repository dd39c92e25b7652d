#include "coverage_measure.hpp"

#include <algorithm>
#include <unordered_map>

namespace cellmap::occupancy {
namespace {
const int kFaces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
}

Coverage measure_coverage(const CoverageGrid& g, double reach) {
  Coverage out;
  const int* n = g.dims();
  const double r2 = reach * reach;
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        if (g.centre(x, y, z).squaredNorm() > r2) continue;
        const std::size_t i = g.index(x, y, z);
        const auto s = g.at(i);
        if (s == CoverageGrid::kOccupied) ++out.seen;
        if (s == CoverageGrid::kFree) ++out.free;
        if (s != CoverageGrid::kUnknown) continue;
        for (const auto& f : kFaces)
          if (g.at(x + f[0], y + f[1], z + f[2]) == CoverageGrid::kFree) {
            out.unseen.push_back(i);
            break;
          }
      }
  return out;
}

std::vector<std::vector<std::size_t>> unseen_patches(const CoverageGrid& g, const std::vector<std::size_t>& unseen) {
  std::unordered_map<std::size_t, int> patch_of;  // cell -> patch, -1 before it is reached
  patch_of.reserve(unseen.size() * 2);
  for (std::size_t c : unseen) patch_of[c] = -1;
  std::vector<std::vector<std::size_t>> patches;
  for (std::size_t first : unseen) {
    if (patch_of[first] >= 0) continue;
    const int id = static_cast<int>(patches.size());
    std::vector<std::size_t> cells{first};
    patch_of[first] = id;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      int p[3];
      g.coords(cells[k], p);
      const int x = p[0], y = p[1], z = p[2];
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            if (!g.inside(x + dx, y + dy, z + dz)) continue;
            auto it = patch_of.find(g.index(x + dx, y + dy, z + dz));
            if (it == patch_of.end() || it->second >= 0) continue;
            it->second = id;
            cells.push_back(it->first);
          }
    }
    std::sort(cells.begin(), cells.end());
    patches.push_back(std::move(cells));
  }
  std::stable_sort(patches.begin(), patches.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return patches;
}

}  // namespace cellmap::occupancy
