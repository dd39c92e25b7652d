#include "cellmap/kit/triangle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cellmap/kit/robot_shapes.hpp"

namespace cellmap::kit {

namespace {
constexpr std::uint32_t kLeaf = 8;
// A point this close to a node's box takes the node's triangles, not its fan (the fan's angles are exact only
// from outside the hull).
constexpr double kBoxMargin = 1e-7;
constexpr double kFar = 2.5;
constexpr double kTrust = 0.1;
}  // namespace

double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
  return 2 * std::atan2(num, den);
}

TriangleBvh::TriangleBvh(const std::vector<Eigen::Vector3d>& vertices,
                         const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  // Weld by position, so a patch's boundary is where the surface is open, not where assimp split a vertex.
  std::vector<std::uint32_t> order(vertices.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    return std::lexicographical_compare(vertices[a].data(), vertices[a].data() + 3, vertices[b].data(), vertices[b].data() + 3);
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> welded(vertices.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    if (i == 0 || less(order[i - 1], order[i])) vertices_.push_back(vertices[order[i]]);
    welded[order[i]] = static_cast<std::uint32_t>(vertices_.size() - 1);
  }
  std::vector<std::array<std::uint32_t, 3>> tris;
  tris.reserve(triangles.size());
  for (const auto& t : triangles) tris.push_back({welded[t[0]], welded[t[1]], welded[t[2]]});
  if (tris.empty()) return;
  std::vector<Eigen::Vector3d> centroids;
  centroids.reserve(tris.size());
  for (const auto& t : tris) centroids.push_back((vertices_[t[0]] + vertices_[t[1]] + vertices_[t[2]]) / 3);
  triangles_ = std::move(tris);
  nodes_.reserve(2 * triangles_.size() / kLeaf + 1);
  std::vector<std::uint32_t> permutation(triangles_.size());
  std::iota(permutation.begin(), permutation.end(), 0u);
  build(0, static_cast<std::uint32_t>(triangles_.size()), centroids, permutation);
  std::vector<std::array<std::uint32_t, 3>> in_order(triangles_.size());
  for (std::size_t i = 0; i < permutation.size(); ++i) in_order[i] = triangles_[permutation[i]];
  triangles_ = std::move(in_order);
  std::vector<std::vector<Edge>> open(nodes_.size());
  boundary(0, open);
}

std::uint32_t TriangleBvh::build(std::uint32_t first, std::uint32_t count, const std::vector<Eigen::Vector3d>& centroids,
                                 std::vector<std::uint32_t>& permutation) {
  const auto id = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.first = first;
  node.count = count;
  if (count <= kLeaf) {
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (std::uint32_t i = first; i < first + count; ++i) {
      const auto& t = triangles_[permutation[i]];
      for (const auto v : t) node.box.extend(vertices_[v]);
      const Eigen::Vector3d n = (vertices_[t[1]] - vertices_[t[0]]).cross(vertices_[t[2]] - vertices_[t[0]]) / 2;
      node.area_normal += n;
      node.area += n.norm();
      moment += n.norm() * centroids[permutation[i]];
    }
    node.centroid = node.area > 0 ? Eigen::Vector3d(moment / node.area) : Eigen::Vector3d(node.box.center());
    for (std::uint32_t i = first; i < first + count; ++i)
      for (const auto v : triangles_[permutation[i]]) node.reach = std::max(node.reach, (vertices_[v] - node.centroid).norm());
  } else {
    Eigen::AlignedBox3d centres;
    for (std::uint32_t i = first; i < first + count; ++i) centres.extend(centroids[permutation[i]]);
    int axis = 0;
    centres.diagonal().maxCoeff(&axis);
    std::nth_element(permutation.begin() + first, permutation.begin() + first + count / 2,
                     permutation.begin() + first + count,
                     [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
    node.left = build(first, count / 2, centroids, permutation);
    node.right = build(first + count / 2, count - count / 2, centroids, permutation);
    // From the children: the reach is a bound (the far field only needs one that does not fall short).
    const Node &l = nodes_[node.left], &r = nodes_[node.right];
    node.box = l.box.merged(r.box);
    node.area_normal = l.area_normal + r.area_normal;
    node.area = l.area + r.area;
    node.centroid = node.area > 0 ? Eigen::Vector3d((l.area * l.centroid + r.area * r.centroid) / node.area)
                                  : Eigen::Vector3d(node.box.center());
    node.reach = std::max(l.reach + (l.centroid - node.centroid).norm(), r.reach + (r.centroid - node.centroid).norm());
  }
  nodes_[id] = node;
  return id;
}

// Each node's open boundary: its triangles' directed edges with every edge met both ways cancelled, kept as
// (low vertex, high vertex) keys in order with a signed count (+1 per low -> high), so a parent merges its
// children's lists in one pass.
void TriangleBvh::boundary(std::uint32_t n, std::vector<std::vector<Edge>>& open) {
  std::vector<Edge>& mine = open[n];
  if (nodes_[n].count <= kLeaf) {
    for (std::uint32_t i = nodes_[n].first; i < nodes_[n].first + nodes_[n].count; ++i)
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = triangles_[i][e], b = triangles_[i][(e + 1) % 3];
        if (a != b) mine.push_back(a < b ? Edge{std::uint64_t{a} << 32 | b, 1} : Edge{std::uint64_t{b} << 32 | a, -1});
      }
    std::sort(mine.begin(), mine.end(), [](const Edge& x, const Edge& y) { return x.key < y.key; });
    std::size_t kept = 0;
    for (std::size_t i = 0; i < mine.size(); ++i) {
      if (kept > 0 && mine[kept - 1].key == mine[i].key) mine[kept - 1].count += mine[i].count;
      else mine[kept++] = mine[i];
      if (mine[kept - 1].count == 0) --kept;
    }
    mine.resize(kept);
  } else {
    boundary(nodes_[n].left, open);
    boundary(nodes_[n].right, open);
    const std::vector<Edge>&l = open[nodes_[n].left], &r = open[nodes_[n].right];
    std::size_t i = 0, j = 0;
    while (i < l.size() || j < r.size()) {
      Edge e;
      if (j == r.size() || (i < l.size() && l[i].key < r[j].key)) e = l[i++];
      else if (i == l.size() || r[j].key < l[i].key) e = r[j++];
      else e = Edge{l[i].key, l[i].count + r[j].count}, ++i, ++j;
      if (e.count != 0) mine.push_back(e);
    }
    // The children's lists are not needed again: the root's is the last one kept.
    std::vector<Edge>().swap(open[nodes_[n].left]);
    std::vector<Edge>().swap(open[nodes_[n].right]);
  }
  Node& node = nodes_[n];
  node.cap_first = static_cast<std::uint32_t>(caps_.size());
  for (const auto& e : mine) {
    const auto lo = static_cast<std::uint32_t>(e.key >> 32), hi = static_cast<std::uint32_t>(e.key);
    for (int k = 0; k < std::abs(e.count); ++k)
      caps_.push_back(e.count > 0 ? std::array<std::uint32_t, 2>{lo, hi} : std::array<std::uint32_t, 2>{hi, lo});
  }
  node.cap_count = static_cast<std::uint32_t>(caps_.size()) - node.cap_first;
  node.use_cap = node.cap_count < node.count;
}

double TriangleBvh::leaf_solid_angle(const Node& node, const Eigen::Vector3d& p) const {
  double sum = 0;
  for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
    const auto& t = triangles_[i];
    sum += solid_angle(vertices_[t[0]] - p, vertices_[t[1]] - p, vertices_[t[2]] - p);
  }
  return sum;
}

double TriangleBvh::node_winding(std::uint32_t n, const Eigen::Vector3d& p) const {
  const Node& node = nodes_[n];
  if (node.use_cap && node.box.exteriorDistance(p) > kBoxMargin) {
    if (node.cap_count == 0) return 0;  // a closed patch
    double sum = 0;
    const Eigen::Vector3d f = vertices_[caps_[node.cap_first][0]] - p;
    for (std::uint32_t i = node.cap_first; i < node.cap_first + node.cap_count; ++i)
      sum += solid_angle(f, vertices_[caps_[i][0]] - p, vertices_[caps_[i][1]] - p);
    return sum;
  }
  if (node.count <= kLeaf) return leaf_solid_angle(node, p);
  return node_winding(node.left, p) + node_winding(node.right, p);
}

double TriangleBvh::node_estimate(std::uint32_t n, const Eigen::Vector3d& p) const {
  const Node& node = nodes_[n];
  const Eigen::Vector3d r = node.centroid - p;
  const double d2 = r.squaredNorm();
  if (d2 > kFar * kFar * node.reach * node.reach) return node.area_normal.dot(r) / (d2 * std::sqrt(d2));
  if (node.count <= kLeaf) return leaf_solid_angle(node, p);
  return node_estimate(node.left, p) + node_estimate(node.right, p);
}

bool TriangleBvh::winding_inside(const Eigen::Vector3d& p) const { return winding_side(p, 0) > 0; }

// Σ over the open edges of length / (distance - r)², over 4π, times r: how far the winding number can move within
// r of p (each edge's Biot-Savart integrand |dl × (x - l)| / |x - l|³ is at most |dl| / |x - l|²); `limit` once
// it would reach it (the sum only grows).
double TriangleBvh::winding_variation(const Eigen::Vector3d& p, double r, double limit) const {
  if (r <= 0 || closed()) return 0;
  const Node& root = nodes_[0];
  double sum = 0;
  const double stop = limit * 4 * M_PI / r;
  for (std::uint32_t i = root.cap_first; i < root.cap_first + root.cap_count; ++i) {
    const Eigen::Vector3d& a = vertices_[caps_[i][0]];
    const Eigen::Vector3d ab = vertices_[caps_[i][1]] - a, ap = p - a;
    const double length2 = ab.squaredNorm();
    const double s = length2 > 0 ? std::clamp(ap.dot(ab) / length2, 0.0, 1.0) : 0.0;
    const double gap = (ap - s * ab).norm() - r;
    if (gap <= 0) return limit;
    sum += std::sqrt(length2) / (gap * gap);
    if (sum >= stop) return limit;
  }
  return sum * r / (4 * M_PI);
}

int TriangleBvh::winding_side(const Eigen::Vector3d& p, double r) const {
  if (nodes_.empty()) return -1;
  // |w| > 0.5 through the whole ball needs |w(p)| - v > 0.5, outside everywhere |w(p)| + v <= 0.5: v >= 0.5 tells nothing.
  const double v = winding_variation(p, r, 0.5);
  if (v >= 0.5) return 0;
  const double estimate = std::abs(node_estimate(0, p) / (4 * M_PI));
  if (estimate - v > 0.5 + kTrust) return 1;
  if (estimate + v < 0.5 - kTrust) return -1;
  const double exact = std::abs(winding_number(p));
  if (exact - v > 0.5) return 1;
  if (exact + v <= 0.5) return -1;
  return 0;
}

double TriangleBvh::winding_number(const Eigen::Vector3d& p) const {
  return nodes_.empty() ? 0.0 : node_winding(0, p) / (4 * M_PI);
}

bool TriangleBvh::node_within(std::uint32_t n, const Eigen::Vector3d& p, double r) const {
  const Node& node = nodes_[n];
  if (node.box.exteriorDistance(p) > r + kBoxMargin) return false;
  if (node.count <= kLeaf) {
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const auto& t = triangles_[i];
      if (point_triangle_distance(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]) <= r) return true;
    }
    return false;
  }
  return node_within(node.left, p, r) || node_within(node.right, p, r);
}

bool TriangleBvh::within(const Eigen::Vector3d& p, double r) const { return !nodes_.empty() && node_within(0, p, r); }

void TriangleBvh::node_distance(std::uint32_t n, const Eigen::Vector3d& p, double& best) const {
  const Node& node = nodes_[n];
  if (node.box.exteriorDistance(p) >= best) return;
  if (node.count <= kLeaf) {
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      const auto& t = triangles_[i];
      best = std::min(best, point_triangle_distance(p, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]));
    }
    return;
  }
  // Nearer box first: its triangles shrink the bound the farther one is pruned with.
  const bool left_first = nodes_[node.left].box.exteriorDistance(p) <= nodes_[node.right].box.exteriorDistance(p);
  node_distance(left_first ? node.left : node.right, p, best);
  node_distance(left_first ? node.right : node.left, p, best);
}

double TriangleBvh::distance(const Eigen::Vector3d& p, double bound) const {
  double best = bound;
  if (!nodes_.empty()) node_distance(0, p, best);
  return best;
}

}  // namespace cellmap::kit
