#include "build.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "cellmap/error.hpp"
#include "key_table.hpp"

namespace cellmap::occupancy {
namespace {

// OctoMap's coordToKeyChecked, for one point, without a tree.
struct KeyMaker {
  double factor;
  bool operator()(const Eigen::Vector3f& p, octomap::OcTreeKey& key) const {
    for (int i = 0; i < 3; ++i) {
      int scaled = int(std::floor(factor * double(p[i]))) + 32768;
      if (scaled < 0 || scaled >= 65536) return false;
      key[i] = octomap::key_type(scaled);
    }
    return true;
  }
};

bool finite(const Eigen::Vector3f& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }

constexpr std::size_t kNoError = std::numeric_limits<std::size_t>::max();
constexpr std::size_t kMarkPointsForTwoThreads = 8000000;

std::string describe_point(const std::string& what, std::size_t i, const Eigen::Vector3f& p, double res) {
  if (!finite(p)) return what + ": point " + std::to_string(i) + " is not finite";
  return what + ": point " + std::to_string(i) + " (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
         std::to_string(p[2]) + ") is outside the map's range of +-" + std::to_string(32768 * res) + " m";
}

float clampf(float v, float lo, float hi) {
  // OctoMap's updateNodeLogOdds: add, then clamp; equal values stay bit-identical.
  if (v < lo) return lo;
  if (v > hi) return hi;
  return v;
}

}  // namespace

std::unique_ptr<octomap::OcTree> mark_points(const std::vector<Eigen::Vector3f>& points, double resolution,
                                             const SensorModel& model, int threads, const std::string& what,
                                             MarkStats* stats) {
  if (points.empty()) throw Error(what + ": no points to mark");
  auto tree = make_tree(resolution, model);
  const KeyMaker keyer{1.0 / resolution};
  const std::size_t n = points.size();
  // Merging a second thread's table costs about what that thread saved: bench_occupancy's mark/ours on 1M
  // points took 63 ms on one thread and 98 ms on two (2 cores, loaded machine; 67 against 140 with each
  // thread keeping its own shard of the key space instead). So one thread, up to sizes beyond those measured.
  threads = n < kMarkPointsForTwoThreads ? 1 : std::max(1, threads);
  std::vector<KeyTable> tables(threads, KeyTable(1024));
  std::vector<std::size_t> bad(threads, kNoError);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int nt = omp_get_num_threads();
    const std::size_t lo = n * t / nt, hi = n * (t + 1) / nt;
    KeyTable& table = tables[t];
    octomap::OcTreeKey key;
    for (std::size_t i = lo; i < hi; ++i) {
      if (!finite(points[i]) || !keyer(points[i], key)) { bad[t] = i; break; }
      table.insert(pack(key));
    }
  }
  std::size_t first_bad = *std::min_element(bad.begin(), bad.end());
  if (first_bad != kNoError) throw Error(describe_point(what, first_bad, points[first_bad], resolution));
  for (int t = 1; t < threads; ++t)
    for (PackedKey k : tables[t].keys()) tables[0].insert(k);

  const float hit = clampf(0.0f + tree->getProbHitLog(), tree->getClampingThresMinLog(), tree->getClampingThresMaxLog());
  std::vector<std::pair<std::uint64_t, float>> cells;
  cells.reserve(tables[0].size());
  for (PackedKey k : tables[0].keys()) cells.emplace_back(morton(k), hit);
  std::sort(cells.begin(), cells.end());
  insert_sorted_cells(*tree, cells);
  if (stats) { stats->points = n; stats->voxels = cells.size(); }
  return tree;
}

namespace {

// One scan's updates, split into shards by key hash so the merge can run one thread per shard.
struct ScanUpdate {
  std::vector<std::vector<PackedKey>> free, occupied;
  std::size_t endpoints = 0;
};

std::size_t shard_of(PackedKey k, std::size_t shards) { return std::size_t(hash_key(k) >> 40) % shards; }

}  // namespace

std::unique_ptr<octomap::OcTree> raycast_scans(const std::vector<RayScan>& scans, double resolution,
                                               const SensorModel& model, double max_range, int threads,
                                               const std::string& what, RaycastStats* stats,
                                               const std::function<void(double)>& progress) {
  if (scans.empty()) throw Error(what + ": no scans to ray-cast");
  auto tree = make_tree(resolution, model);
  const octomap::OcTree& t = *tree;
  const KeyMaker keyer{1.0 / resolution};
  threads = std::max(1, threads);
  const std::size_t shards = std::size_t(threads);

  // Check every point up front: OctoMap would wrap keys of far points silently.
  for (std::size_t s = 0; s < scans.size(); ++s) {
    const PointSpan pts = scans[s].points;
    const std::string w = what + ": scan " + std::to_string(s);
    if (pts.empty()) throw Error(w + ": no points");
    if (!finite(scans[s].origin)) throw Error(w + ": sensor origin is not finite");
    octomap::OcTreeKey k;
    if (!keyer(scans[s].origin, k)) throw Error(w + ": sensor origin is outside the map's range");
    for (std::size_t i = 0; i < pts.size(); ++i)
      if (!finite(pts[i]) || !keyer(pts[i], k)) throw Error(describe_point(w, i, pts[i], resolution));
  }

  std::vector<ScanUpdate> updates(scans.size());
  std::atomic<std::size_t> done{0};
#pragma omp parallel num_threads(threads)
  {
    KeyTable endpoints(1 << 14), free_cells(1 << 16), occupied_cells(1 << 14);
    octomap::KeyRay ray;
    std::vector<octomap::point3d> centers;
#pragma omp for schedule(dynamic, 1)
    for (std::size_t s = 0; s < scans.size(); ++s) {
      const PointSpan pts = scans[s].points;
      const octomap::point3d origin(scans[s].origin[0], scans[s].origin[1], scans[s].origin[2]);
      endpoints.clear();
      free_cells.clear();
      occupied_cells.clear();
      centers.clear();
      // Discretize exactly as computeDiscreteUpdate: one ray per endpoint voxel, to its centre.
      for (const auto& p : pts) {
        octomap::OcTreeKey k = t.coordToKey(octomap::point3d(p[0], p[1], p[2]));
        if (endpoints.insert(pack(k))) centers.push_back(t.keyToCoord(k));
      }
      for (const auto& p : centers) {
        if (max_range < 0.0 || (p - origin).norm() <= max_range) {
          if (t.computeRayKeys(origin, p, ray))
            for (const auto& k : ray) free_cells.insert(pack(k));
          octomap::OcTreeKey k;
          if (t.coordToKeyChecked(p, k)) occupied_cells.insert(pack(k));
        } else {
          octomap::point3d end = origin + (p - origin).normalized() * float(max_range);
          if (t.computeRayKeys(origin, end, ray))
            for (const auto& k : ray) free_cells.insert(pack(k));
        }
      }
      ScanUpdate& u = updates[s];
      u.endpoints = centers.size();
      u.free.resize(shards);
      u.occupied.resize(shards);
      for (PackedKey k : free_cells.keys())
        if (!occupied_cells.contains(k)) u.free[shard_of(k, shards)].push_back(k);
      for (PackedKey k : occupied_cells.keys()) u.occupied[shard_of(k, shards)].push_back(k);
      std::size_t d = ++done;
      if (progress) progress(0.8 * double(d) / double(scans.size()));
    }
  }

  // Apply the scans in order, per cell, as sequential insertPointCloud calls would: clamping makes the
  // order matter, the shard split does not.
  const float miss = t.getProbMissLog(), hit = t.getProbHitLog();
  const float lo = t.getClampingThresMinLog(), hi = t.getClampingThresMaxLog();
  std::vector<std::vector<std::pair<std::uint64_t, float>>> shard_cells(shards);
#pragma omp parallel for num_threads(threads) schedule(static, 1)
  for (std::size_t sh = 0; sh < shards; ++sh) {
    KeyValueTable values(1 << 16);
    for (const auto& u : updates) {
      for (PackedKey k : u.free[sh]) { float& v = values[k]; v = clampf(v + miss, lo, hi); }
      for (PackedKey k : u.occupied[sh]) { float& v = values[k]; v = clampf(v + hit, lo, hi); }
    }
    values.append_morton(shard_cells[sh]);
  }
  std::vector<std::pair<std::uint64_t, float>> cells;
  std::size_t total = 0;
  for (auto& c : shard_cells) total += c.size();
  cells.reserve(total);
  for (auto& c : shard_cells) cells.insert(cells.end(), c.begin(), c.end());
  std::sort(cells.begin(), cells.end());
  if (progress) progress(0.9);
  insert_sorted_cells(*tree, cells);

  if (stats) {
    *stats = {};
    for (std::size_t s = 0; s < scans.size(); ++s) {
      stats->points += scans[s].points.size();
      stats->endpoints += updates[s].endpoints;
      for (std::size_t sh = 0; sh < shards; ++sh) {
        stats->free_updates += updates[s].free[sh].size();
        stats->occupied_updates += updates[s].occupied[sh].size();
      }
    }
  }
  return tree;
}

}  // namespace cellmap::occupancy
