#pragma once
// The cells of a dense box grid a segment crosses, in order (Amanatides and Woo's walk), for the plugins that cast
// rays through one: occupancy.coverage (what a walk has seen) and robot.register (where the frames saw through the
// robot). Header-only: the kit library links nothing for it.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace cellmap::kit {

// A box of n[0] x n[1] x n[2] cells of side `leaf`, its corner at lo; cell (x, y, z) is index (z n1 + y) n0 + x.
struct BoxGrid {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  double leaf = 1, inv_leaf = 1;
  int n[3] = {0, 0, 0};

  BoxGrid() = default;
  BoxGrid(const Eigen::Vector3d& corner, double side, int nx, int ny, int nz)
      : lo(corner), leaf(side), inv_leaf(1 / side), n{nx, ny, nz} {}
  std::size_t cells() const { return std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]); }

  // The cell holding p, false outside the box.
  bool cell_of(const Eigen::Vector3d& p, int c[3]) const {
    for (int k = 0; k < 3; ++k) {
      const double f = (p[k] - lo[k]) * inv_leaf;
      if (!(f >= 0) || f >= n[k]) return false;
      c[k] = static_cast<int>(f);
    }
    return true;
  }
  std::size_t index(int x, int y, int z) const {
    return (std::size_t(z) * std::size_t(n[1]) + std::size_t(y)) * std::size_t(n[0]) + std::size_t(x);
  }
};

// The cells the segment from `from` to `to` crosses inside the box, in order, each given to visit(index); the cell
// holding `to` is left out when `skip_last`. A segment wholly outside the box visits nothing. visit returns false
// to stop the walk.
template <class Visit>
void walk_segment(const BoxGrid& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to, bool skip_last,
                  Visit&& visit) {
  const Eigen::Vector3d d = to - from;
  // The part of the segment inside the box, as t in [t0, t1] (slabs).
  double t0 = 0, t1 = 1;
  for (int k = 0; k < 3; ++k) {
    const double lo = g.lo[k], hi = lo + g.n[k] * g.leaf;
    if (d[k] == 0) {
      if (from[k] < lo || from[k] >= hi) return;
      continue;
    }
    double a = (lo - from[k]) / d[k], b = (hi - from[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  if (t0 > t1) return;
  const double len = d.norm();
  if (len == 0) return;
  // Half a thousandth of a cell inside the box, so the first and last cells are the box's.
  const double nudge = 5e-4 * g.leaf / len;
  const Eigen::Vector3d start = from + d * std::min(t0 + nudge, t1);
  int c[3], last[3];
  const bool ends_inside = g.cell_of(to, last);
  if (!g.cell_of(start, c)) return;
  int step[3];
  double t_max[3], t_delta[3];
  for (int k = 0; k < 3; ++k) {
    const double cell_lo = g.lo[k] + c[k] * g.leaf;
    if (d[k] > 0) {
      step[k] = 1;
      t_delta[k] = g.leaf / d[k];
      t_max[k] = (cell_lo + g.leaf - from[k]) / d[k];
    } else if (d[k] < 0) {
      step[k] = -1;
      t_delta[k] = -g.leaf / d[k];
      t_max[k] = (cell_lo - from[k]) / d[k];
    } else {
      step[k] = 0;
      t_delta[k] = t_max[k] = std::numeric_limits<double>::infinity();
    }
  }
  for (;;) {
    const bool at_end = ends_inside && c[0] == last[0] && c[1] == last[1] && c[2] == last[2];
    if (at_end && skip_last) return;
    if (!visit(g.index(c[0], c[1], c[2])) || at_end) return;
    const int k = t_max[0] < t_max[1] ? (t_max[0] < t_max[2] ? 0 : 2) : (t_max[1] < t_max[2] ? 1 : 2);
    if (t_max[k] > t1) return;
    c[k] += step[k];
    if (c[k] < 0 || c[k] >= g.n[k]) return;
    t_max[k] += t_delta[k];
  }
}

}  // namespace cellmap::kit
