#include "voxel_eval.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <set>

#include "cellmap/error.hpp"

namespace cellmap::eval {

VoxelReport evaluate_voxels(const octomap::OcTree& map, const std::vector<GtObject>& objects, const VoxelParams& p) {
  VoxelReport rep;
  const double res = map.getResolution();
  rep.resolution = res;
  std::vector<int> eval_ids;
  if (p.evaluate.empty()) {
    for (std::size_t i = 0; i < objects.size(); ++i)
      if (objects[i].category != "floor" && objects[i].category != "wall") eval_ids.push_back(static_cast<int>(i));
  } else {
    for (const auto& n : p.evaluate) {
      auto it = std::find_if(objects.begin(), objects.end(), [&](const GtObject& o) { return o.name == n; });
      if (it == objects.end()) throw Error("eval.voxels: no ground-truth object named '" + n + "'");
      eval_ids.push_back(static_cast<int>(it - objects.begin()));
    }
  }
  if (eval_ids.empty()) throw Error("eval.voxels: no object to evaluate");
  std::vector<int> eval_slot(objects.size(), -1);
  for (std::size_t k = 0; k < eval_ids.size(); ++k) eval_slot[eval_ids[k]] = static_cast<int>(k);

  // Per-object and per-solid boxes.
  std::vector<Eigen::Vector3d> olo(objects.size(), Eigen::Vector3d::Constant(1e300)), ohi(objects.size(), Eigen::Vector3d::Constant(-1e300));
  struct SolidRef { int object; const GtSolid* s; Eigen::Vector3d lo, hi; };
  std::vector<SolidRef> solids;
  for (std::size_t i = 0; i < objects.size(); ++i)
    for (const auto& s : objects[i].solids) {
      SolidRef r{static_cast<int>(i), &s, {}, {}};
      bounds(s, r.lo, r.hi);
      olo[i] = olo[i].cwiseMin(r.lo);
      ohi[i] = ohi[i].cwiseMax(r.hi);
      solids.push_back(r);
    }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int id : eval_ids) {
    lo = lo.cwiseMin(olo[id]);
    hi = hi.cwiseMax(ohi[id]);
  }
  lo.array() -= p.margin + res;
  hi.array() += p.margin + res;
  // Voxel i spans [i*res, (i+1)*res): OctoMap's own grid.
  const Eigen::Vector3i i0 = (lo / res).array().floor().cast<int>(), i1 = (hi / res).array().ceil().cast<int>();
  const Eigen::Vector3i n = i1 - i0;
  const std::size_t N = std::size_t(n.x()) * n.y() * n.z();
  if (N > 200000000) throw Error("eval.voxels: the evaluated region has too many voxels (" + std::to_string(N) + ")");
  auto idx = [&](int x, int y, int z) { return (std::size_t(z) * n.y() + y) * n.x() + x; };

  std::vector<signed char> state(N);   // 1 occupied, 0 free, -1 unknown
  std::vector<int> truth(N, -1);       // evaluated slot that truly fills the voxel most
  std::vector<char> solid(N, 0);       // truly filled by any object
  const int S = std::max(1, p.samples);
#pragma omp parallel for schedule(dynamic, 16)
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const std::size_t i = idx(x, y, z);
        const Eigen::Vector3d vlo = (i0 + Eigen::Vector3i(x, y, z)).cast<double>() * res;
        const Eigen::Vector3d c = vlo.array() + 0.5 * res;
        const octomap::OcTreeNode* node = map.search(c.x(), c.y(), c.z());
        state[i] = node ? (map.isNodeOccupied(node) ? 1 : 0) : -1;
        double best = 0;
        for (const auto& r : solids) {
          if ((r.hi.array() < vlo.array()).any() || (r.lo.array() > vlo.array() + res).any()) continue;
          int inside_count = 0;
          for (int a = 0; a < S; ++a)
            for (int b = 0; b < S; ++b)
              for (int d = 0; d < S; ++d)
                inside_count += inside(*r.s, vlo + Eigen::Vector3d(a + 0.5, b + 0.5, d + 0.5) * (res / S));
          const double frac = double(inside_count) / (S * S * S);
          if (inside_count == 0 || frac <= p.min_overlap) continue;
          solid[i] = 1;
          const int slot = eval_slot[r.object];
          if (slot >= 0 && frac > best) {
            best = frac;
            truth[i] = slot;
          }
        }
      }

  // Flood from the boundary through voxels free both in the map and in truth.
  std::vector<char> reached(N, 0);
  std::deque<std::size_t> q;
  auto passable = [&](std::size_t i) { return state[i] != 1 && !solid[i]; };
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x)
        if (x == 0 || y == 0 || z == 0 || x == n.x() - 1 || y == n.y() - 1 || z == n.z() - 1) {
          const auto i = idx(x, y, z);
          if (passable(i)) reached[i] = 1, q.push_back(i);
        }
  const long sx = 1, sy = n.x(), sz = long(n.x()) * n.y();
  while (!q.empty()) {
    const auto i = q.front();
    q.pop_front();
    const int x = int(i % n.x()), y = int((i / n.x()) % n.y()), z = int(i / sz);
    const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
    for (const auto& v : nb) {
      if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[0] >= n.x() || v[1] >= n.y() || v[2] >= n.z()) continue;
      const auto j = idx(v[0], v[1], v[2]);
      if (!reached[j] && passable(j)) reached[j] = 1, q.push_back(j);
    }
  }
  (void)sx;
  (void)sy;

  rep.objects.resize(eval_ids.size());
  for (std::size_t k = 0; k < eval_ids.size(); ++k) rep.objects[k].name = objects[eval_ids[k]].name;
  for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
      for (int x = 0; x < n.x(); ++x) {
        const auto i = idx(x, y, z);
        if (truth[i] >= 0) {
          auto& c = rep.objects[truth[i]];
          ++c.truth;
          if (state[i] != 1) {
            ++c.fn;
            c.fn_unknown += state[i] < 0;
            bool touch = false;
            const int nb[6][3] = {{x - 1, y, z}, {x + 1, y, z}, {x, y - 1, z}, {x, y + 1, z}, {x, y, z - 1}, {x, y, z + 1}};
            for (const auto& v : nb)
              if (v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[0] < n.x() && v[1] < n.y() && v[2] < n.z())
                touch = touch || reached[idx(v[0], v[1], v[2])];
            (touch ? c.fn_reachable : c.fn_hidden)++;
          }
        } else if (state[i] == 1 && !solid[i]) {
          const Eigen::Vector3d c = (i0 + Eigen::Vector3i(x, y, z)).cast<double>().array() * res + 0.5 * res;
          int best = -1;
          double best_d = 1e300;
          for (std::size_t k = 0; k < eval_ids.size(); ++k) {
            const int id = eval_ids[k];
            const double d = (c.cwiseMax(olo[id]).cwiseMin(ohi[id]) - c).norm();
            if (d < best_d) best_d = d, best = static_cast<int>(k);
          }
          if (best >= 0 && best_d <= p.margin + 0.5 * std::sqrt(3.0) * res) ++rep.objects[best].fp;
          else ++rep.fp_elsewhere;
        }
      }
  rep.total.name = "total";
  for (const auto& c : rep.objects) {
    rep.total.truth += c.truth;
    rep.total.fp += c.fp;
    rep.total.fn += c.fn;
    rep.total.fn_hidden += c.fn_hidden;
    rep.total.fn_reachable += c.fn_reachable;
    rep.total.fn_unknown += c.fn_unknown;
  }
  return rep;
}

}  // namespace cellmap::eval
