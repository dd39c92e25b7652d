#include "radius_outlier.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "cell_grid.hpp"
#include "pcl_distance.hpp"

namespace cellmap::filters {

std::vector<std::uint8_t> radius_outlier_keep(const std::vector<Eigen::Vector3f>& points, const RadiusOutlierOptions& o) {
  const std::size_t n = points.size();
  if (!(o.radius > 0)) throw Error(fmt::format("radius {} is not positive", o.radius));
  const std::uint32_t need = static_cast<std::uint32_t>(std::max(0, o.min_neighbors)) + 1;  // counts the point itself
  std::vector<std::uint8_t> keep(n, 1);
  if (n == 0 || need <= 1) return keep;
  const double r2 = o.radius * o.radius;
  // A hair under radius/2: any two points of one cell are closer than radius even after float rounding, and a
  // neighbour is never more than two cells away.
  const double cell = o.radius * 0.5 * (1.0 + 1e-5);
  const int threads = std::max(1, o.threads);
  CellGrid grid(points, cell, threads);
  const auto& s = grid.sorted();
  const auto& order = grid.order();
  const double prune = r2 * (1.0 + 1e-5);

  // The 124 cells around, nearest first, so a point usually has its neighbours after a few of them; each is
  // looked up in the hash table only when a point of the cell first needs it.
  struct Offset {
    int dx, dy, dz;
  };
  std::vector<Offset> offsets;
  for (int dz = -2; dz <= 2; ++dz)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (dx || dy || dz) offsets.push_back({dx, dy, dz});
  const auto gap = [](const Offset& o) {
    const auto g = [](int d) { return std::max(0, std::abs(d) - 1); };
    return g(o.dx) * g(o.dx) + g(o.dy) * g(o.dy) + g(o.dz) * g(o.dz);
  };
  std::stable_sort(offsets.begin(), offsets.end(), [&](const Offset& a, const Offset& b) { return gap(a) < gap(b); });
  constexpr std::int64_t kUnknown = -2;

#pragma omp parallel num_threads(threads)
  {
    std::vector<std::int64_t> id(offsets.size());
    std::vector<Eigen::Vector3d> lo(offsets.size());
#pragma omp for schedule(dynamic, 64)
    for (std::size_t c = 0; c < grid.cells(); ++c) {
      const std::uint32_t own = grid.count(c);
      if (own >= need) continue;
      const auto k = grid.coords_of_cell(c);
      std::fill(id.begin(), id.end(), kUnknown);
      for (std::uint32_t j = grid.begin(c); j < grid.end(c); ++j) {
        const Eigen::Vector3f& p = s[j];
        std::uint32_t found = own;
        for (std::size_t o = 0; o < offsets.size() && found < need; ++o) {
          if (id[o] == kUnknown) {
            const CellGrid::Coords q{k[0] + offsets[o].dx, k[1] + offsets[o].dy, k[2] + offsets[o].dz};
            id[o] = grid.find(q);
            lo[o] = Eigen::Vector3d(grid.corner(0, q[0]), grid.corner(1, q[1]), grid.corner(2, q[2]));
          }
          if (id[o] < 0 || box_sq_dist(p, lo[o], cell) > prune) continue;
          for (std::uint32_t q = grid.begin(id[o]), e = grid.end(id[o]); q < e; ++q)
            if (static_cast<double>(flann_sq_dist(p, s[q])) <= r2 && ++found >= need) break;
        }
        keep[order[j]] = found >= need;
      }
    }
  }
  return keep;
}

}  // namespace cellmap::filters
