#include "coverage_cast.hpp"

#include <omp.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "cellmap/error.hpp"

namespace cellmap::occupancy {
namespace {

// OctoMap's default sensor model as log-odds: log(0.7 / 0.3) per hit, log(0.4 / 0.6) per miss.
constexpr double kHit = 0.8472978603872037;
constexpr double kMiss = -0.4054651081081644;

// Whether the segment o -> p passes within r of the origin.
bool meets_ball(const Eigen::Vector3d& o, const Eigen::Vector3d& p, double r) {
  const Eigen::Vector3d d = p - o;
  const double dd = d.squaredNorm();
  const double t = dd > 0 ? std::clamp(-o.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (o + t * d).squaredNorm() <= r * r;
}

// Where the segment o -> p enters the ball of radius r about the origin (o itself when inside); the segment is
// known to meet the ball.
Eigen::Vector3d ball_entry(const Eigen::Vector3d& o, const Eigen::Vector3d& p, double r) {
  if (o.squaredNorm() <= r * r) return o;
  const Eigen::Vector3d d = p - o;
  const double a = d.squaredNorm(), b = o.dot(d), c = o.squaredNorm() - r * r;
  const double disc = std::max(0.0, b * b - a * c);
  return o + std::clamp((-b - std::sqrt(disc)) / a, 0.0, 1.0) * d;
}

// One thread's counts, a cell's in one record so that a ray's step touches one cache line: hits, misses, and the
// scan that last touched the cell with how (an endpoint, an endpoint whose ray misses the reach, or free), so that
// a scan updates each cell once and its hits win over its misses, as OctoMap's computeUpdate does.
struct CellTally {
  std::uint32_t stamp = 0;  // scan + 1, times 4, plus kEnd, kSkip or kFree
  std::uint16_t hits = 0, misses = 0;
};
constexpr std::uint32_t kEnd = 1, kSkip = 2, kFree = 3;

struct Tally {
  std::vector<CellTally> cells;
  std::vector<std::size_t> ends;          // this scan's endpoint cells
  std::vector<Eigen::Vector3d> through;   // this scan's points outside the grid whose rays cross the reach
  CastStats stats;
  explicit Tally(std::size_t n) : cells(n) {}

  static bool this_scan(const CellTally& c, std::uint32_t scan) { return c.stamp >> 2 == scan; }
  // A miss, once a scan and never on one of the scan's endpoints.
  void miss(std::size_t i, std::uint32_t scan) {
    CellTally& c = cells[i];
    if (this_scan(c, scan)) return;
    c.stamp = scan << 2 | kFree;
    if (c.misses < std::numeric_limits<std::uint16_t>::max()) ++c.misses;
  }
};

std::string describe(const std::string& what, std::size_t scan, std::size_t point) {
  return what + ": scan " + std::to_string(scan) + ", point " + std::to_string(point) + " is not finite";
}

void cast_scan(const CoverageGrid& g, const ScanSet& scans, std::size_t s, const Eigen::Isometry3d& to_grid,
               const CastOptions& opt, const std::string& what, Tally& t) {
  const auto scan = static_cast<std::uint32_t>(s + 1);
  const Eigen::Vector3d o = to_grid * scans.scans[s].origin;
  if (!o.allFinite()) throw Error(what + ": scan " + std::to_string(s) + "'s origin is not finite");
  const PointSpan pts = scans.points_of(s);
  // A ray to a cell's centre stands for rays up to a half diagonal away, and a cell whose centre is in reach sticks
  // out of it by as much: rays that pass within reach plus a cell's diagonal are cast.
  const double r = opt.reach + g.leaf() * std::sqrt(3.0);
  t.ends.clear();
  t.through.clear();
  // Each point straight into grid coordinates, in float: the grid is metres across, a float's error there is
  // micrometres; the points outside the grid, few, are moved again in double for their rays.
  const Eigen::Matrix3f rot = to_grid.linear().cast<float>();
  const Eigen::Vector3f shift = to_grid.translation().cast<float>();
  const float inv = float(1 / g.leaf());
  const Eigen::Matrix3f to_cell = rot * inv;
  const Eigen::Vector3f cell_shift = (shift - g.lo().cast<float>()) * inv;
  const int* n = g.dims();
  for (std::size_t i = 0; i < pts.size(); i += std::size_t(opt.ray_step)) {
    const Eigen::Vector3f f = to_cell * pts[i] + cell_shift;
    ++t.stats.points;
    if (!(f.x() >= 0 && f.y() >= 0 && f.z() >= 0 && f.x() < n[0] && f.y() < n[1] && f.z() < n[2])) {
      const Eigen::Vector3d p = (rot * pts[i] + shift).cast<double>();
      if (!p.allFinite()) throw Error(describe(what, s, i));
      if (meets_ball(o, p, r)) t.through.push_back(p);
      continue;
    }
    const int c[3] = {int(f.x()), int(f.y()), int(f.z())};
    if (c[0] >= n[0] || c[1] >= n[1] || c[2] >= n[2]) continue;  // a float just under n rounds up to it
    // An endpoint cell once a scan; the ball test on its centre, which stands for every ray into it.
    const std::size_t e = g.index(c[0], c[1], c[2]);
    CellTally& ct = t.cells[e];
    if (Tally::this_scan(ct, scan)) continue;
    if (!meets_ball(o, g.centre(c[0], c[1], c[2]), r)) {
      ct.stamp = scan << 2 | kSkip;
      continue;
    }
    ct.stamp = scan << 2 | kEnd;
    t.ends.push_back(e);
  }
  for (std::size_t e : t.ends) {
    // One ray per endpoint cell, to its centre, as OctoMap's discretized insertion casts.
    walk_segment(g, ball_entry(o, g.centre(e), r), g.centre(e), true, [&](std::size_t c) { t.miss(c, scan); return true; });
    if (t.cells[e].hits < std::numeric_limits<std::uint16_t>::max()) ++t.cells[e].hits;
  }
  for (const auto& p : t.through)
    walk_segment(g, ball_entry(o, p, r), p, false, [&](std::size_t c) { t.miss(c, scan); return true; });
  t.stats.rays += t.ends.size() + t.through.size();
}

}  // namespace

CastStats cast_scans(CoverageGrid& grid, const ScanSet& scans, const Eigen::Isometry3d& to_grid,
                     const CastOptions& opt, const std::string& what) {
  const std::size_t n = grid.size();
  const int threads = std::max(1, std::min<int>(opt.threads, static_cast<int>(scans.scans.size())));
  std::vector<Tally> tallies;
  tallies.reserve(std::size_t(threads));
  for (int i = 0; i < threads; ++i) tallies.emplace_back(n);
  // The first bad scan's error, whichever thread met it first.
  std::size_t error_scan = std::numeric_limits<std::size_t>::max();
  std::string error;
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1)
  for (std::size_t s = 0; s < scans.scans.size(); ++s) {
    try {
      cast_scan(grid, scans, s, to_grid, opt, what, tallies[std::size_t(omp_get_thread_num())]);
    } catch (const std::exception& e) {
#pragma omp critical(coverage_cast_error)
      if (s < error_scan) error_scan = s, error = e.what();
    }
  }
  if (!error.empty()) throw Error(error);
  CastStats total;
  for (std::size_t c = 0; c < n; ++c) {
    double hits = 0, misses = 0;
    for (const auto& t : tallies) hits += t.cells[c].hits, misses += t.cells[c].misses;
    if (hits + misses == 0) continue;
    grid.set(c, hits * kHit + misses * kMiss > 0 ? CoverageGrid::kOccupied : CoverageGrid::kFree);
  }
  for (const auto& t : tallies) total.rays += t.stats.rays, total.points += t.stats.points;
  return total;
}

}  // namespace cellmap::occupancy
