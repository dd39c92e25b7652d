#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace cellmap::mapping {

// The map that ICP registers against: a hashed voxel grid keeping, per voxel, the moments of the points in it,
// and a centroid and a surface normal from the 3x3x3 neighbourhood. Cheap to grow frame by frame, and a nearest
// "surface element" query costs 27 lookups instead of a k-d tree rebuild per frame.
class VoxelMap {
 public:
  explicit VoxelMap(double voxel) : voxel_(voxel), inv_(1.0 / voxel) {}

  // Adds world points, then refreshes the normals of every voxel whose neighbourhood changed.
  void insert(const std::vector<Eigen::Vector3f>& points, int threads);

  // Nearest centroid with a normal among the voxels around p, no farther than max_distance.
  bool nearest(const Eigen::Vector3d& p, double max_distance, Eigen::Vector3d& centroid, Eigen::Vector3d& normal) const;
  // The plane of the voxel p falls in (its centroid and normal), when it has one and p lies within max_distance of
  // it; else nearest()'s. One lookup where the surface is, for a point-to-plane term, instead of 27.
  bool plane_at(const Eigen::Vector3d& p, double max_distance, Eigen::Vector3d& centroid, Eigen::Vector3d& normal) const;

  std::size_t size() const { return cells_.size(); }
  double voxel() const { return voxel_; }

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    std::uint32_t count = 0;
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    bool has_normal = false;
  };
  static std::uint64_t key(std::int64_t x, std::int64_t y, std::int64_t z);
  std::uint64_t key_of(const Eigen::Vector3d& p, std::int64_t& x, std::int64_t& y, std::int64_t& z) const;
  void refresh(std::uint64_t k, std::int64_t x, std::int64_t y, std::int64_t z, Cell& cell) const;

  double voxel_, inv_;
  std::unordered_map<std::uint64_t, Cell> cells_;
};

}  // namespace cellmap::mapping
