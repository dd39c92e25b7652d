#include "bvh.hpp"

#include <algorithm>
#include <limits>

#include "cellmap/error.hpp"

namespace cellmap::sim {

Bvh::Bvh(const TriangleMesh& mesh) {
  const auto n = static_cast<std::uint32_t>(mesh.triangles.size());
  if (n == 0) throw Error("ray casting: the scene has no triangles");
  order_.resize(n);
  std::vector<Eigen::Vector3f> centroids(n), lo(n), hi(n);
  normals_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    order_[i] = i;
    const auto& t = mesh.triangles[i];
    const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    centroids[i] = (a + b + c) / 3.0f;
    lo[i] = a.cwiseMin(b).cwiseMin(c);
    hi[i] = a.cwiseMax(b).cwiseMax(c);
    Eigen::Vector3f nn = (b - a).cross(c - a);
    normals_[i] = nn.norm() > 0 ? Eigen::Vector3f(nn.normalized()) : Eigen::Vector3f::UnitZ();
  }
  nodes_.reserve(n);
  build(0, n, centroids, lo, hi);
  v0_.resize(n);
  e1_.resize(n);
  e2_.resize(n);
  for (std::uint32_t k = 0; k < n; ++k) {
    const auto& t = mesh.triangles[order_[k]];
    v0_[k] = mesh.vertices[t[0]];
    e1_[k] = mesh.vertices[t[1]] - mesh.vertices[t[0]];
    e2_[k] = mesh.vertices[t[2]] - mesh.vertices[t[0]];
  }
}

// Median split on the widest centroid axis: simple, and within a small factor of SAH for cell-sized scenes.
std::uint32_t Bvh::build(std::uint32_t first, std::uint32_t count, const std::vector<Eigen::Vector3f>& c,
                         const std::vector<Eigen::Vector3f>& lo, const std::vector<Eigen::Vector3f>& hi) {
  const auto index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  node.lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
  node.hi = -node.lo;
  Eigen::Vector3f clo = node.lo, chi = node.hi;
  for (std::uint32_t k = first; k < first + count; ++k) {
    const auto i = order_[k];
    node.lo = node.lo.cwiseMin(lo[i]);
    node.hi = node.hi.cwiseMax(hi[i]);
    clo = clo.cwiseMin(c[i]);
    chi = chi.cwiseMax(c[i]);
  }
  if (count <= 4) {
    node.first = first;
    node.count = count;
    nodes_[index] = node;
    return index;
  }
  int axis = 0;
  (chi - clo).maxCoeff(&axis);
  const std::uint32_t mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](std::uint32_t a, std::uint32_t b) { return c[a][axis] < c[b][axis]; });
  node.count = 0;
  nodes_[index] = node;
  const auto left = build(first, mid - first, c, lo, hi);
  const auto right = build(mid, first + count - mid, c, lo, hi);
  nodes_[index].first = left;
  nodes_[index].right = right;
  return index;
}

namespace {
inline bool slab(const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, const Eigen::Vector3f& o,
                 const Eigen::Vector3f& inv, float t_max, float& t_enter) {
  const Eigen::Vector3f t0 = (lo - o).cwiseProduct(inv), t1 = (hi - o).cwiseProduct(inv);
  const float tn = t0.cwiseMin(t1).maxCoeff(), tf = t0.cwiseMax(t1).minCoeff();
  t_enter = tn;
  return tf >= std::max(tn, 0.0f) && tn <= t_max;
}
}  // namespace

template <bool AnyHit>
Hit Bvh::trace(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max) const {
  Hit best;
  best.t = t_max;
  const Eigen::Vector3f inv(1.0f / d.x(), 1.0f / d.y(), 1.0f / d.z());
  std::uint32_t stack[64];
  int sp = 0;
  stack[sp++] = 0;
  while (sp > 0) {
    const Node& n = nodes_[stack[--sp]];
    float te;
    if (!slab(n.lo, n.hi, o, inv, best.t, te)) continue;
    if (n.count > 0) {
      for (std::uint32_t k = n.first; k < n.first + n.count; ++k) {
        // Moeller-Trumbore
        const Eigen::Vector3f p = d.cross(e2_[k]);
        const float det = e1_[k].dot(p);
        if (std::abs(det) < 1e-12f) continue;
        const float id = 1.0f / det;
        const Eigen::Vector3f s = o - v0_[k];
        const float u = s.dot(p) * id;
        if (u < 0.0f || u > 1.0f) continue;
        const Eigen::Vector3f q = s.cross(e1_[k]);
        const float v = d.dot(q) * id;
        if (v < 0.0f || u + v > 1.0f) continue;
        const float t = e2_[k].dot(q) * id;
        if (t > 1e-5f && t < best.t) {
          best.t = t;
          best.triangle = order_[k];
          best.hit = true;
          if (AnyHit) return best;
        }
      }
    } else if (sp < 62) {
      // Visit the nearer child first so the far one is usually culled by best.t.
      float tl, tr;
      const Node &l = nodes_[n.first], &r = nodes_[n.right];
      const bool hl = slab(l.lo, l.hi, o, inv, best.t, tl), hr = slab(r.lo, r.hi, o, inv, best.t, tr);
      if (hl && hr) {
        if (tl < tr) { stack[sp++] = n.right; stack[sp++] = n.first; }
        else { stack[sp++] = n.first; stack[sp++] = n.right; }
      } else if (hl) stack[sp++] = n.first;
      else if (hr) stack[sp++] = n.right;
    }
  }
  return best;
}

Hit Bvh::intersect(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max) const {
  return trace<false>(o, d, t_max);
}

bool Bvh::occluded(const Eigen::Vector3f& o, const Eigen::Vector3f& d, float t_max) const {
  return trace<true>(o, d, t_max).hit;
}

}  // namespace cellmap::sim
