#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

namespace cellmap::robot {

// A static 3-D k-d tree over a borrowed point array (the caller keeps the points alive and unchanged).
// Nearest-neighbour queries take a distance bound, which is what ICP asks for and what prunes most of the tree.
class KdTree {
 public:
  KdTree() = default;
  explicit KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size = 12);

  struct Hit {
    std::int32_t index = -1;  // -1: nothing within the bound
    float dist2 = std::numeric_limits<float>::infinity();
  };
  // Nearest point within sqrt(max_dist2) of q.
  Hit nearest(const Eigen::Vector3f& q, float max_dist2 = std::numeric_limits<float>::infinity()) const;
  // Indices of every point within `radius` of q, appended to out.
  void radius(const Eigen::Vector3f& q, float radius, std::vector<std::int32_t>& out) const;

  std::size_t size() const { return order_.size(); }
  bool empty() const { return order_.empty(); }

 private:
  struct NodeRec {
    float split = 0;
    std::int32_t begin = 0, end = 0;  // range in order_ (leaf) or children (inner: left = self+1)
    std::int32_t right = -1;          // -1 for a leaf
    std::int8_t axis = 0;
  };
  std::int32_t build(std::int32_t begin, std::int32_t end, int depth);
  void nearest_rec(std::int32_t node, const Eigen::Vector3f& q, float rd, Eigen::Vector3f& off, Hit& best) const;
  void radius_rec(std::int32_t node, const Eigen::Vector3f& q, float r2, std::vector<std::int32_t>& out) const;

  const std::vector<Eigen::Vector3f>* pts_ = nullptr;
  std::vector<Eigen::Vector3f> local_;  // points in tree order, for cache-friendly leaves
  std::vector<std::int32_t> order_;
  std::vector<NodeRec> nodes_;
  int leaf_size_ = 12;
};

}  // namespace cellmap::robot
