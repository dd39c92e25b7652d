#include "cellmap/kit/kdtree.hpp"

#include <algorithm>
#include <numeric>

namespace cellmap::kit {

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points, int leaf_size) : leaf_size_(std::max(1, leaf_size)) {
  order_.resize(points.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (!order_.empty()) {
    nodes_.reserve(2 * points.size() / leaf_size_ + 2);
    build(points, 0, static_cast<std::int32_t>(order_.size()));
  }
  local_.resize(order_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) local_[i] = points[order_[i]];
}

std::int32_t KdTree::build(const std::vector<Eigen::Vector3f>& pts, std::int32_t begin, std::int32_t end) {
  const auto id = static_cast<std::int32_t>(nodes_.size());
  nodes_.push_back({});
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= leaf_size_) return id;
  // Split the widest extent: robot and room clouds are far from cubic, so cycling axes would waste depth.
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (std::int32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(pts[order_[i]]);
    hi = hi.cwiseMax(pts[order_[i]]);
  }
  int axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::int32_t mid = begin + (end - begin) / 2;
  std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                   [&](std::int32_t a, std::int32_t b) { return pts[a][axis] < pts[b][axis]; });
  nodes_[id].axis = static_cast<std::int8_t>(axis);
  nodes_[id].split = pts[order_[mid]][axis];
  build(pts, begin, mid);
  const std::int32_t right = build(pts, mid, end);
  nodes_[id].right = right;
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

namespace {
bool closer(const KdTree::Hit& a, const KdTree::Hit& b) { return a.dist2 < b.dist2; }
}  // namespace

void KdTree::knn(const Eigen::Vector3f& q, int k, std::vector<Hit>& out) const {
  out.clear();
  if (nodes_.empty() || k <= 0) return;
  out.reserve(static_cast<std::size_t>(k));
  Eigen::Vector3f off = Eigen::Vector3f::Zero();
  knn_rec(0, q, 0.0f, off, k, out);
  std::sort_heap(out.begin(), out.end(), closer);
}

// `heap` is a max-heap on distance holding the best k so far; its top bounds the search once it is full.
void KdTree::knn_rec(std::int32_t node, const Eigen::Vector3f& q, float rd, Eigen::Vector3f& off, int k,
                     std::vector<Hit>& heap) const {
  const NodeRec& n = nodes_[node];
  const auto full = [&] { return static_cast<int>(heap.size()) == k; };
  if (n.right < 0) {
    for (std::int32_t i = n.begin; i < n.end; ++i) {
      const float d2 = (local_[i] - q).squaredNorm();
      if (!full()) {
        heap.push_back({order_[i], d2});
        std::push_heap(heap.begin(), heap.end(), closer);
      } else if (d2 < heap.front().dist2) {
        std::pop_heap(heap.begin(), heap.end(), closer);
        heap.back() = {order_[i], d2};
        std::push_heap(heap.begin(), heap.end(), closer);
      }
    }
    return;
  }
  const float diff = q[n.axis] - n.split;
  knn_rec(diff < 0 ? node + 1 : n.right, q, rd, off, k, heap);
  const float old = off[n.axis];
  const float far_rd = rd - old * old + diff * diff;
  if (!full() || far_rd < heap.front().dist2) {
    off[n.axis] = diff;
    knn_rec(diff < 0 ? n.right : node + 1, q, far_rd, off, k, heap);
    off[n.axis] = old;
  }
}

}  // namespace cellmap::kit
