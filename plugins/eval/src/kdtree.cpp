#include "kdtree.hpp"

#include <algorithm>
#include <limits>

#include "cellmap/error.hpp"

namespace cellmap::eval {

namespace {
constexpr std::uint32_t kLeaf = 12;
}

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points) : pts_(points) {
  if (pts_.empty()) throw Error("k-d tree: the reference cloud is empty");
  index_.resize(pts_.size());
  for (std::uint32_t i = 0; i < index_.size(); ++i) index_[i] = i;
  nodes_.reserve(2 * pts_.size() / kLeaf + 2);
  build(0, static_cast<std::uint32_t>(pts_.size()), 0);
}

std::uint32_t KdTree::build(std::uint32_t begin, std::uint32_t end, int depth) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  if (end - begin <= kLeaf) {
    nodes_[id].begin = begin;
    nodes_[id].end = end;
    return id;
  }
  Eigen::Vector3f lo = pts_[begin], hi = pts_[begin];
  for (std::uint32_t i = begin; i < end; ++i) {
    lo = lo.cwiseMin(pts_[i]);
    hi = hi.cwiseMax(pts_[i]);
  }
  int dim = 0;
  (hi - lo).maxCoeff(&dim);
  const std::uint32_t mid = begin + (end - begin) / 2;
  // Sort points and their original indices together through a permutation of positions.
  std::vector<std::uint32_t> perm(end - begin);
  for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = begin + i;
  std::nth_element(perm.begin(), perm.begin() + (mid - begin), perm.end(),
                   [&](std::uint32_t a, std::uint32_t b) { return pts_[a][dim] < pts_[b][dim]; });
  std::vector<Eigen::Vector3f> p(perm.size());
  std::vector<std::uint32_t> ix(perm.size());
  for (std::uint32_t i = 0; i < perm.size(); ++i) {
    p[i] = pts_[perm[i]];
    ix[i] = index_[perm[i]];
  }
  std::copy(p.begin(), p.end(), pts_.begin() + begin);
  std::copy(ix.begin(), ix.end(), index_.begin() + begin);
  nodes_[id].dim = dim;
  nodes_[id].split = pts_[mid][dim];
  const auto l = build(begin, mid, depth + 1);
  const auto r = build(mid, end, depth + 1);
  nodes_[id].left = l;
  nodes_[id].right = r;
  return id;
}

void KdTree::search(std::uint32_t n, const Eigen::Vector3f& q, std::uint32_t& best, float& best_d2) const {
  const Node& node = nodes_[n];
  if (node.dim < 0) {
    for (std::uint32_t i = node.begin; i < node.end; ++i) {
      const float d2 = (pts_[i] - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best = i;
      }
    }
    return;
  }
  const float diff = q[node.dim] - node.split;
  const std::uint32_t near = diff < 0 ? node.left : node.right, far = diff < 0 ? node.right : node.left;
  search(near, q, best, best_d2);
  if (diff * diff < best_d2) search(far, q, best, best_d2);
}

std::pair<std::uint32_t, float> KdTree::nearest(const Eigen::Vector3f& q, float max_d2) const {
  constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t best = kNone;
  float d2 = max_d2;
  search(0, q, best, d2);
  if (best == kNone) return {kNone, std::numeric_limits<float>::infinity()};
  return {index_[best], d2};
}

}  // namespace cellmap::eval
