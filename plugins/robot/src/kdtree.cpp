#include "kdtree.hpp"

#include <algorithm>
#include <numeric>

namespace cellmap::robot {

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size)
    : pts_(&points), leaf_size_(std::max(1, leaf_size)) {
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (!order_.empty()) {
    nodes_.reserve(2 * points.size() / leaf_size_ + 2);
    build(0, static_cast<std::int32_t>(order_.size()), 0);
  }
  local_.resize(order_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) local_[i] = points[order_[i]];
}

std::int32_t KdTree::build(std::int32_t begin, std::int32_t end, int depth) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  if (end - begin <= leaf_size_) {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  // Split the widest extent: robot and room clouds are far from cubic, so cycling axes would waste depth.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (std::int32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin((*pts_)[order_[i]]);
    hi = hi.cwiseMax((*pts_)[order_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::int32_t a, std::int32_t b) { return (*pts_)[a][axis] < (*pts_)[b][axis]; });
  nodes_[id].axis = static_cast<std::int8_t>(axis);
  nodes_[id].split = (*pts_)[order_[mid]][axis];
  build(begin, mid, depth + 1);
  const std::int32_t right = build(mid, end, depth + 1);
  nodes_[id].right = right;
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  (void)depth;
  return id;
}

KdTree::Hit KdTree::nearest(const Eigen::Vector3f& q, float max_dist2) const {
  Hit best;
  best.dist2 = max_dist2;
  Eigen::Vector3f off = Eigen::Vector3f::Zero();
  if (!nodes_.empty()) nearest_rec(0, q, 0.0f, off, best);
  if (best.index < 0) best.dist2 = std::numeric_limits<float>::infinity();
  return best;
}

// `rd` is the squared distance from q to the node's cell along the split planes seen so far and `off` its
// per-axis parts (Arya & Mount's incremental distance): far cells are skipped on the whole offset, not on
// one axis, which matters when most queries have no neighbour within the bound.
void KdTree::nearest_rec(std::int32_t node, const Eigen::Vector3f& q, float rd, Eigen::Vector3f& off,
                         Hit& best) const {
  const NodeRec& n = nodes_[node];
  if (n.right < 0) {
    for (std::int32_t i = n.begin; i < n.end; ++i) {
      const float d2 = (local_[i] - q).squaredNorm();
      if (d2 < best.dist2) {
        best.dist2 = d2;
        best.index = order_[i];
      }
    }
    return;
  }
  const float diff = q[n.axis] - n.split;
  const std::int32_t near_child = diff < 0 ? node + 1 : n.right;
  const std::int32_t far_child = diff < 0 ? n.right : node + 1;
  nearest_rec(near_child, q, rd, off, best);
  const float old = off[n.axis];
  const float far_rd = rd - old * old + diff * diff;
  if (far_rd < best.dist2) {
    off[n.axis] = diff;
    nearest_rec(far_child, q, far_rd, off, best);
    off[n.axis] = old;
  }
}

void KdTree::radius(const Eigen::Vector3f& q, float r, std::vector<std::int32_t>& out) const {
  if (!nodes_.empty()) radius_rec(0, q, r * r, out);
}

void KdTree::radius_rec(std::int32_t node, const Eigen::Vector3f& q, float r2, std::vector<std::int32_t>& out) const {
  const NodeRec& n = nodes_[node];
  if (n.right < 0) {
    for (std::int32_t i = n.begin; i < n.end; ++i)
      if ((local_[i] - q).squaredNorm() <= r2) out.push_back(order_[i]);
    return;
  }
  const float diff = q[n.axis] - n.split;
  if (diff < 0 || diff * diff <= r2) radius_rec(node + 1, q, r2, out);
  if (diff >= 0 || diff * diff <= r2) radius_rec(n.right, q, r2, out);
}

}  // namespace cellmap::robot
