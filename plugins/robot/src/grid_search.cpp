#include "grid_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace cellmap::robot {

namespace {
// A dense occupancy bitmap over the crop's bounds, dilated by one voxel so near misses still count.
struct Occupancy {
  Eigen::Vector3f origin;
  float inv = 1;
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::uint8_t> cells;

  Occupancy(const std::vector<Eigen::Vector3f>& pts, float voxel) : inv(1.0f / voxel) {
    Eigen::AlignedBox3f box;
    for (const auto& p : pts) box.extend(p);
    origin = box.min() - Eigen::Vector3f::Constant(2 * voxel);
    const Eigen::Vector3f ext = (box.max() - origin) * inv;
    nx = static_cast<int>(ext.x()) + 3;
    ny = static_cast<int>(ext.y()) + 3;
    nz = static_cast<int>(ext.z()) + 3;
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(nx) * ny * nz, 0);
    for (const auto& p : pts) raw[index(cell(p))] = 1;
    cells.assign(raw.size(), 0);
    for (int z = 1; z + 1 < nz; ++z)
      for (int y = 1; y + 1 < ny; ++y)
        for (int x = 1; x + 1 < nx; ++x) {
          if (!raw[index({x, y, z})]) continue;
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) cells[index({x + dx, y + dy, z + dz})] = 1;
        }
  }
  Eigen::Vector3i cell(const Eigen::Vector3f& p) const {
    return ((p - origin) * inv).array().floor().cast<int>();
  }
  std::size_t index(const Eigen::Vector3i& c) const {
    return (static_cast<std::size_t>(c.z()) * ny + c.y()) * nx + c.x();
  }
  bool occupied(const Eigen::Vector3f& p) const {
    const Eigen::Vector3i c = cell(p);
    if (c.x() < 0 || c.y() < 0 || c.z() < 0 || c.x() >= nx || c.y() >= ny || c.z() >= nz) return false;
    return cells[index(c)] != 0;
  }
};
}  // namespace

std::vector<Candidate> grid_search(const std::vector<Eigen::Vector3f>& crop, const std::vector<Eigen::Vector3f>& robot,
                                   const std::vector<Eigen::Isometry3d>& starts, const SearchOptions& opt) {
  const Occupancy occ(crop, static_cast<float>(opt.voxel));
  std::vector<Eigen::Vector3f> sample;
  const std::size_t stride = std::max<std::size_t>(1, robot.size() / std::max(1, opt.model_points));
  for (std::size_t i = 0; i < robot.size(); i += stride) sample.push_back(robot[i]);

  const int nxy = static_cast<int>(std::floor(opt.radius / opt.step + 1e-9));
  const int nyaw = static_cast<int>(std::floor(opt.yaw / opt.yaw_step + 1e-9));
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& s : starts)
    for (int k = -nyaw; k <= nyaw; ++k)
      for (int iy = -nxy; iy <= nxy; ++iy)
        for (int ix = -nxy; ix <= nxy; ++ix) {
          const Eigen::Vector2d d(ix * opt.step, iy * opt.step);
          if (d.norm() > opt.radius + 1e-9) continue;
          Eigen::Isometry3d p = s;
          p.translation().head<2>() += d;
          // Yaw about the map's vertical through the base, keeping the seed's small tilt.
          p.linear() = Eigen::AngleAxisd(k * opt.yaw_step, Eigen::Vector3d::UnitZ()).toRotationMatrix() * s.linear();
          poses.push_back(p);
        }
  std::vector<double> score(poses.size(), 0);
#pragma omp parallel for num_threads(opt.threads) schedule(dynamic, 16)
  for (long i = 0; i < static_cast<long>(poses.size()); ++i) {
    const Eigen::Isometry3f T = poses[i].cast<float>();
    int hits = 0;
    for (const auto& q : sample) hits += occ.occupied(T * q);
    score[i] = static_cast<double>(hits) / static_cast<double>(sample.size());
  }
  std::vector<std::size_t> order(poses.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });

  // Distinct candidates: a neighbour of a better pose is the same basin, not a new guess.
  std::vector<Candidate> out;
  for (std::size_t i : order) {
    if (static_cast<int>(out.size()) >= opt.candidates) break;
    bool distinct = true;
    for (const auto& c : out) {
      const Eigen::Isometry3d d = c.base_in_map.inverse() * poses[i];
      if (d.translation().norm() < 2.5 * opt.step && Eigen::AngleAxisd(d.linear()).angle() < 2.5 * opt.yaw_step)
        distinct = false;
    }
    if (distinct) out.push_back({poses[i], score[i]});
  }
  return out;
}

}  // namespace cellmap::robot
