#include "see_through.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "cellmap/kit/grid_walk.hpp"

namespace cellmap::robot {

namespace {

// A ray counts when it crosses a sample's tangent plane this close to it: a disc about the robot cloud's sample
// spacing (7 mm on robot.model's default density). The crossing, not the distance to the ray: a ray passing
// just outside a curved link or an edge passes close to samples whose surface it never went through.
constexpr double kRadius = 0.008;
// ... and ends this far beyond it: a ray that ends on the robot's own surface, give or take the range noise, saw
// the robot, not past it.
constexpr double kBeyond = 0.05;
// ... and crosses the surface at more than 15 degrees: a ray grazing a silhouette passes close to samples it
// never went through.
constexpr double kMinCrossing = 0.26;  // |cos| of the angle to the normal, cos 75 deg
// A sample with a map point this close was seen where it is: a ray through it is one of the frames that saw
// it a few millimetres off (each frame's own pose error, at a silhouette), not the room behind it.
constexpr double kSeen = 0.02;
// The samples' grid: a ray visits the cells it passes through and tests the samples in them; at least kSeen.
constexpr double kCell = 0.02;
// Rays tested per scan at most: a full-resolution frame (a fuser without scan_voxel) holds ~100k points, which
// say no more about a robot-sized object than a few thousand spread over the image do.
constexpr std::size_t kRaysPerScan = 4000;

// A dense grid over the samples' box (a hash lookup per cell stepped cost most of the time): cell c's samples
// are points[start[c], start[c + 1]). At most kMaxCells cells; a larger box gets larger cells.
constexpr double kMaxCells = 8e6;

struct Grid {
  std::vector<Eigen::Vector3d> points, normals;  // posed in the scans' frame, sorted by cell
  std::vector<std::uint32_t> start;
  kit::BoxGrid box;  // over the samples' box, grown by kRadius
};

Grid build_grid(const PointCloud& robot, const Eigen::Isometry3d& base_to_map) {
  Grid g;
  std::vector<Eigen::Vector3d> p(robot.size()), n(robot.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (std::size_t i = 0; i < robot.size(); ++i) {
    p[i] = base_to_map * robot.points[i].cast<double>();
    n[i] = base_to_map.linear() * robot.normals[i].cast<double>().normalized();
    lo = lo.cwiseMin(p[i]);
    hi = hi.cwiseMax(p[i]);
  }
  lo.array() -= kRadius;
  hi.array() += kRadius;
  const Eigen::Vector3d size = hi - lo;
  const double cell = std::max(kCell, std::cbrt(size.prod() / kMaxCells));
  const Eigen::Array3i dims = (size / cell).array().floor().cast<int>() + 1;
  g.box = kit::BoxGrid(lo, cell, dims.x(), dims.y(), dims.z());
  const std::size_t cells = g.box.cells();
  std::vector<std::size_t> of(p.size());
  g.start.assign(cells + 1, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    int c[3] = {0, 0, 0};
    if (!g.box.cell_of(p[i], c))  // the box holds every sample; a rounding at its far face is its last cell
      for (int k = 0; k < 3; ++k)
        c[k] = std::clamp(static_cast<int>((p[i][k] - g.box.lo[k]) * g.box.inv_leaf), 0, g.box.n[k] - 1);
    of[i] = g.box.index(c[0], c[1], c[2]);
    ++g.start[of[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
  std::vector<std::uint32_t> fill(g.start.begin(), g.start.end() - 1);
  g.points.resize(p.size());
  g.normals.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::uint32_t at = fill[of[i]]++;
    g.points[at] = p[i];
    g.normals[at] = n[i];
  }
  return g;
}

// Marks in `hit` the samples the ray o + t d, t up to `end`, passes through.
void cast(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double end, const Grid& g, std::vector<char>& hit) {
  kit::walk_segment(g.box, o, o + end * d, false, [&](std::size_t c) {
    for (std::uint32_t j = g.start[c]; j < g.start[c + 1]; ++j) {
      const Eigen::Vector3d& n = g.normals[j];
      const double facing = d.dot(n);
      if (std::abs(facing) < kMinCrossing) continue;
      const double at = (g.points[j] - o).dot(n) / facing;  // where the ray crosses the sample's tangent plane
      if (at <= 0 || at > end) continue;
      if ((o + at * d - g.points[j]).squaredNorm() > kRadius * kRadius) continue;
      hit[j] = 1;
    }
    return true;
  });
}

// Marks in `seen` the samples with a map point within kSeen (the map points near the samples' cells).
void mark_seen(const Grid& g, const PointCloud& map, std::vector<char>& seen) {
  const kit::BoxGrid& b = g.box;
  for (const auto& pf : map.points) {
    const Eigen::Vector3d p = pf.cast<double>();
    const Eigen::Array3i c = ((p - b.lo) * b.inv_leaf).array().floor().cast<int>();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Eigen::Array3i q = c + Eigen::Array3i(dx, dy, dz);
          if ((q < 0).any() || q.x() >= b.n[0] || q.y() >= b.n[1] || q.z() >= b.n[2]) continue;
          const std::size_t k = b.index(q.x(), q.y(), q.z());
          for (std::uint32_t j = g.start[k]; j < g.start[k + 1]; ++j)
            if ((g.points[j] - p).squaredNorm() < kSeen * kSeen) seen[j] = 1;
        }
  }
}

}  // namespace

SeenThrough seen_through(const PointCloud& robot, const Eigen::Isometry3d& base_to_map, const ScanSet& scans,
                         const PointCloud& map, int threads) {
  SeenThrough out;
  out.samples = robot.size();
  if (robot.empty() || !robot.has_normals() || !scans.cloud) return out;
  for (std::size_t i = 0; i < robot.size(); ++i)
    if (!robot.points[i].allFinite() || !robot.normals[i].allFinite())
      throw Error(fmt::format("robot.register: robot cloud point {} is not finite", i));
  const Grid g = build_grid(robot, base_to_map);
  const auto& pts = scans.cloud->points;
  for (std::size_t s = 0; s < scans.scans.size(); ++s)  // checked here: the casting below runs in parallel
    if (scans.scans[s].begin > scans.scans[s].end || scans.scans[s].end > pts.size())
      throw Error(fmt::format("robot.register: scan {} names points [{}, {}) of a cloud of {}", s,
                              scans.scans[s].begin, scans.scans[s].end, pts.size()));
  std::vector<char> hit(g.points.size(), 0);
  std::size_t rays = 0;
#pragma omp parallel num_threads(std::max(1, threads)) reduction(+ : rays)
  {
    std::vector<char> mine(g.points.size(), 0);
#pragma omp for schedule(dynamic, 4)
    for (std::size_t s = 0; s < scans.scans.size(); ++s) {
      const auto& scan = scans.scans[s];
      const std::size_t n = scan.end - scan.begin, stride = std::max<std::size_t>(1, (n + kRaysPerScan - 1) / kRaysPerScan);
      for (std::size_t i = scan.begin; i < scan.end; i += stride) {
        const Eigen::Vector3d q = pts[i].cast<double>();
        Eigen::Vector3d d = q - scan.origin;
        const double length = d.norm();
        if (!std::isfinite(length) || length <= kBeyond) continue;  // a NaN point or origin casts no ray
        d /= length;
        ++rays;
        cast(scan.origin, d, length - kBeyond, g, mine);
      }
    }
#pragma omp critical
    for (std::size_t j = 0; j < mine.size(); ++j) hit[j] |= mine[j];
  }
  out.rays = rays;
  std::vector<char> seen(g.points.size(), 0);
  mark_seen(g, map, seen);
  for (std::size_t j = 0; j < hit.size(); ++j) hit[j] = hit[j] && !seen[j];
  const Eigen::Isometry3d map_to_base = base_to_map.inverse();
  for (std::size_t j = 0; j < hit.size(); ++j)
    if (hit[j]) {
      ++out.seen_through;
      out.centre += map_to_base * g.points[j];
    }
  if (out.seen_through > 0) out.centre /= static_cast<double>(out.seen_through);
  return out;
}

}  // namespace cellmap::robot
