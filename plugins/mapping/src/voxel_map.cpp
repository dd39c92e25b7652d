#include "voxel_map.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <unordered_set>

namespace cellmap::mapping {

namespace {
constexpr std::int64_t kBias = 1 << 20;  // 21 bits per axis: +-1M voxels around the origin
}

std::uint64_t VoxelMap::key(std::int64_t x, std::int64_t y, std::int64_t z) {
  const auto m = [](std::int64_t v) { return static_cast<std::uint64_t>(v + kBias) & 0x1FFFFFull; };
  return (m(x) << 42) | (m(y) << 21) | m(z);
}

std::uint64_t VoxelMap::key_of(const Eigen::Vector3d& p, std::int64_t& x, std::int64_t& y, std::int64_t& z) const {
  x = static_cast<std::int64_t>(std::floor(p.x() * inv_));
  y = static_cast<std::int64_t>(std::floor(p.y() * inv_));
  z = static_cast<std::int64_t>(std::floor(p.z() * inv_));
  return key(x, y, z);
}

void VoxelMap::insert(const std::vector<Eigen::Vector3f>& points, int threads) {
  std::unordered_set<std::uint64_t> touched;
  std::vector<std::array<std::int64_t, 3>> touched_xyz;
  for (const auto& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    std::int64_t x, y, z;
    const auto k = key_of(p, x, y, z);
    Cell& c = cells_[k];
    c.sum += p;
    c.outer += p * p.transpose();
    ++c.count;
    if (touched.insert(k).second) touched_xyz.push_back({x, y, z});
  }
  std::unordered_set<std::uint64_t> dirty;
  std::vector<std::array<std::int64_t, 3>> dirty_xyz;
  for (const auto& t : touched_xyz)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto k = key(t[0] + dx, t[1] + dy, t[2] + dz);
          if (cells_.count(k) && dirty.insert(k).second) dirty_xyz.push_back({t[0] + dx, t[1] + dy, t[2] + dz});
        }
  // Only values change from here on, never the table, so the neighbourhood reads are safe in parallel.
  std::vector<Cell*> cells(dirty_xyz.size());
  std::vector<std::uint64_t> keys(dirty_xyz.size());
  for (std::size_t i = 0; i < dirty_xyz.size(); ++i) {
    keys[i] = key(dirty_xyz[i][0], dirty_xyz[i][1], dirty_xyz[i][2]);
    cells[i] = &cells_.find(keys[i])->second;
  }
  const std::int64_t n = static_cast<std::int64_t>(dirty_xyz.size());
#pragma omp parallel for num_threads(threads) schedule(dynamic, 256)
  for (std::int64_t i = 0; i < n; ++i)
    refresh(keys[i], dirty_xyz[i][0], dirty_xyz[i][1], dirty_xyz[i][2], *cells[i]);
}

void VoxelMap::refresh(std::uint64_t, std::int64_t x, std::int64_t y, std::int64_t z, Cell& cell) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  double count = 0;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        auto it = cells_.find(key(x + dx, y + dy, z + dz));
        if (it == cells_.end()) continue;
        sum += it->second.sum;
        outer += it->second.outer;
        count += it->second.count;
      }
  cell.centroid = cell.sum / cell.count;
  cell.has_normal = false;
  if (count < 6) return;
  const Eigen::Vector3d mean = sum / count;
  const Eigen::Matrix3d cov = outer / count - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  const Eigen::Vector3d ev = es.eigenvalues();
  // A plane has one small eigenvalue; an edge, a corner or a lone speck has none clearly smaller.
  if (!(ev(1) > 0) || ev(0) > 0.25 * ev(1)) return;
  cell.normal = es.eigenvectors().col(0);
  cell.has_normal = true;
}

bool VoxelMap::nearest(const Eigen::Vector3d& p, double max_distance, Eigen::Vector3d& centroid,
                       Eigen::Vector3d& normal) const {
  std::int64_t x, y, z;
  key_of(p, x, y, z);
  double best = max_distance * max_distance;
  bool found = false;
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) {
        auto it = cells_.find(key(x + dx, y + dy, z + dz));
        if (it == cells_.end() || !it->second.has_normal) continue;
        const double d = (it->second.centroid - p).squaredNorm();
        if (d <= best) {
          best = d;
          centroid = it->second.centroid;
          normal = it->second.normal;
          found = true;
        }
      }
  return found;
}

bool VoxelMap::plane_at(const Eigen::Vector3d& p, double max_distance, Eigen::Vector3d& centroid,
                        Eigen::Vector3d& normal) const {
  std::int64_t x, y, z;
  const auto it = cells_.find(key_of(p, x, y, z));
  if (it != cells_.end() && it->second.has_normal &&
      std::abs(it->second.normal.dot(p - it->second.centroid)) <= max_distance) {
    centroid = it->second.centroid;
    normal = it->second.normal;
    return true;
  }
  return nearest(p, max_distance, centroid, normal);
}

}  // namespace cellmap::mapping
