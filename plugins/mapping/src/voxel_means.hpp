#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include <tsl/robin_map.h>

#include "cellmap/kit/huge_pages.hpp"
#include "cellmap/kit/radix_sort.hpp"
#include "cellmap/types/scans.hpp"

namespace cellmap::mapping {

// Points reduced to one per voxel, the mean of those in it, kept as sums so that frames can be added one after
// another: a live walk's map then grows with the surface seen, not with the frames (docs/live.md). Voxels are
// filter.voxel_grid's (kit/voxel_index.hpp), so the reduced cloud passes that filter unchanged. The sums are
// integers (2^-24 m, below a float's step beyond 1 m) and the means come out in voxel order, so the same points
// give the same cloud, bit for bit, in whatever order and grouping they were added: a walk fused at once on two
// threads and one fused frame by frame as it streams.
class SortedVoxels;

class VoxelMeans {
 public:
  explicit VoxelMeans(double leaf);

  // Throws Error "<what>: point (x, y, z) ..." for a point beyond the grid's reach (2^20 voxels from the origin).
  void add(PointSpan points, const std::string& what);
  // other's sums added to these: as if its points had been added here.
  void add(const SortedVoxels& other);
  void clear();
  void reserve(std::size_t voxels);

  std::size_t size() const { return cells_.size(); }
  double leaf() const { return leaf_; }
  // The means in voxel order (x fastest, then y, then z: PCL's), appended to out.
  void append_means(std::vector<Eigen::Vector3f>& out) const;

 private:
  friend class SortedVoxels;
  struct Sums {
    std::int64_t x = 0, y = 0, z = 0;
    std::uint32_t count = 0;
    Sums& operator+=(const Sums& o) {
      x += o.x;
      y += o.y;
      z += o.z;
      count += o.count;
      return *this;
    }
  };
  struct Mix {
    std::size_t operator()(std::uint64_t k) const {
      k ^= k >> 33;
      k *= 0xff51afd7ed558ccdULL;
      k ^= k >> 33;
      k *= 0xc4ceb9fe1a85ec53ULL;
      return static_cast<std::size_t>(k ^ (k >> 33));
    }
  };
  double leaf_;
  float inv_;
  // The sums live in the table: one cache miss a point on a map of tens of MB. On huge pages, as fresh memory's
  // 4 KB page faults cost more than the hashing.
  tsl::robin_map<std::uint64_t, Sums, Mix, std::equal_to<std::uint64_t>, kit::HugePageAllocator<std::pair<std::uint64_t, Sums>>>
      cells_;
};

// The same sums, kept as an array in voxel order and grown a batch of frames at a time by sorting (radix, kit):
// the whole walk reduced at the cost of streaming it, where hashing every point into a map of tens of MB costs
// a cache miss a point (the 144-frame demo walk: 0.6 s more than the unreduced fusion on two threads).
class SortedVoxels {
 public:
  explicit SortedVoxels(double leaf);
  // The points of `frames[0, count)` (what[f] names frame f in an error), gathered; sorted and merged in a few
  // million points at a time.
  void add(const std::vector<std::vector<Eigen::Vector3f>>& frames, std::size_t count, const std::vector<const std::string*>& what,
           int threads);
  // Merges what add() still holds; before size(), append_means() and VoxelMeans::add(*this).
  void flush(int threads);
  std::size_t size() const { return cells_.size(); }
  void append_means(std::vector<Eigen::Vector3f>& out) const;

 private:
  friend class VoxelMeans;
  struct Cell {
    std::uint64_t key;
    VoxelMeans::Sums sums;
  };
  struct Bounds {
    std::int64_t lo[3], hi[3];
  };
  void require_flushed() const;
  double leaf_;
  float inv_;
  std::vector<Cell, kit::HugePageAllocator<Cell>> cells_, merged_, batch_;
  std::vector<std::vector<Cell, kit::HugePageAllocator<Cell>>> parts_;  // a thread's stretch of a batch
  // Kept from batch to batch: fresh memory's page faults cost more than the sort.
  std::vector<Eigen::Vector3f, kit::HugePageAllocator<Eigen::Vector3f>> points_;
  Bounds bounds_;
  kit::Scratch<std::uint64_t> packed_[2];
  kit::Scratch<kit::WideItem> wide_[2];
};

}  // namespace cellmap::mapping
