#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace cellmap::eval {

// An exact nearest-neighbour k-d tree over 3-D points; read-only after build, so queries may run in parallel.
class KdTree {
 public:
  explicit KdTree(const std::vector<Eigen::Vector3f>& points);
  // Index of the nearest point and its squared distance. With a bound, only points within sqrt(max_d2) are
  // looked at (the search prunes far more), and a query with none gets squared distance infinity.
  std::pair<std::uint32_t, float> nearest(const Eigen::Vector3f& q,
                                          float max_d2 = std::numeric_limits<float>::max()) const;
  std::size_t size() const { return pts_.size(); }

 private:
  struct Node {
    float split = 0;
    std::int32_t dim = -1;      // -1: leaf
    std::uint32_t begin = 0, end = 0;  // leaf range in pts_
    std::uint32_t left = 0, right = 0;
  };
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, int depth);
  void search(std::uint32_t node, const Eigen::Vector3f& q, std::uint32_t& best, float& best_d2) const;

  std::vector<Eigen::Vector3f> pts_;  // reordered so every leaf is contiguous
  std::vector<std::uint32_t> index_;  // original index of pts_[i]
  std::vector<Node> nodes_;
};

}  // namespace cellmap::eval
