#pragma once
// The k-d tree every plugin uses (robot's ICP and self-filter, eval's cloud distances). It measured faster than
// Debian's nanoflann on the same data in the same run (framework/kit/README.md, bench_kdtree).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace cellmap::kit {

// A static 3-D k-d tree. It keeps its own copy of the points in tree order (leaves are contiguous, which is
// what makes the scans fast), so the caller's array may go away. Read-only after build: queries may run in
// parallel.
class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size = 12);

  struct Hit {
    std::int32_t index = -1;  // into the points given at build; -1: nothing within the bound
    float dist2 = std::numeric_limits<float>::infinity();
  };
  // Nearest point within sqrt(max_dist2) of q: the bound prunes most of the tree when queries are far.
  Hit nearest(const Eigen::Vector3f& q, float max_dist2 = std::numeric_limits<float>::infinity()) const;
  // Indices of every point within `radius` of q, appended to out (in no particular order).
  void radius(const Eigen::Vector3f& q, float radius, std::vector<std::int32_t>& out) const;
  // The k nearest points, nearest first (fewer when the tree holds fewer); `out` is replaced.
  void knn(const Eigen::Vector3f& q, int k, std::vector<Hit>& out) const;

  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

 private:
  struct NodeRec {
    float split = 0;
    std::int32_t begin = 0, end = 0;  // range in order_; an inner node's left child is the next record
    std::int32_t right = -1;          // -1 for a leaf
    std::int8_t axis = 0;
  };
  std::int32_t build(const std::vector<Eigen::Vector3f>& pts, std::int32_t begin, std::int32_t end);
  void nearest_rec(std::int32_t node, const Eigen::Vector3f& q, float rd, Eigen::Vector3f& off, Hit& best) const;
  void radius_rec(std::int32_t node, const Eigen::Vector3f& q, float r2, std::vector<std::int32_t>& out) const;
  void knn_rec(std::int32_t node, const Eigen::Vector3f& q, float rd, Eigen::Vector3f& off, int k,
               std::vector<Hit>& heap) const;

  std::vector<Eigen::Vector3f> local_;  // points in tree order
  std::vector<std::int32_t> order_;     // local_[i] is points[order_[i]]
  std::vector<NodeRec> nodes_;
  int leaf_size_ = 12;
};

}  // namespace cellmap::kit
