// occupancy.build's paths against OctoMap on the same data in the same run:
//   mark: 1M points at 5 cm vs unique keys + updateNode, and vs insertPointCloud;
//   raycast: 50 scans of 20k points from different origins vs insertPointCloud(discretize = true).
// After the runs it checks that each pair produced the same cells.
#include <benchmark/benchmark.h>
#include <octomap/OcTree.h>

#include <cstdio>
#include <memory>

#include "../test/room.hpp"
#include "build.hpp"
#include "tree_ops.hpp"

using namespace cellmap::occupancy;

namespace {

constexpr double kLeaf = 0.05;
const std::vector<Eigen::Vector3f>& cloud() {
  static const auto c = room::cloud(1'000'000);
  return c;
}
struct Scans {
  std::vector<std::vector<Eigen::Vector3f>> points;
  std::vector<RayScan> scans;
  std::vector<octomap::Pointcloud> peer;
};
const Scans& scans() {
  static const Scans s = [] {
    Scans s;
    for (unsigned i = 0; i < 50; ++i) s.points.push_back(room::scan(room::origin(i), 20'000, 300 + i));
    for (unsigned i = 0; i < 50; ++i) {
      s.scans.push_back({room::origin(i), s.points[i]});
      octomap::Pointcloud pc;
      for (const auto& p : s.points[i]) pc.push_back(p[0], p[1], p[2]);
      s.peer.push_back(std::move(pc));
    }
    return s;
  }();
  return s;
}

std::unique_ptr<octomap::OcTree> mark_ours, mark_peer, ray_ours, ray_peer;

void BM_MarkOurs(benchmark::State& st) {
  const auto& pts = cloud();
  for (auto _ : st) mark_ours = mark_points(pts, kLeaf, {}, int(st.range(0)), "cloud");
}

void BM_MarkPeerUpdateNodeUniqueKeys(benchmark::State& st) {
  const auto& pts = cloud();
  for (auto _ : st) {
    auto t = std::make_unique<octomap::OcTree>(kLeaf);
    octomap::KeySet keys;
    octomap::OcTreeKey k;
    for (const auto& p : pts)
      if (t->coordToKeyChecked(p[0], p[1], p[2], k)) keys.insert(k);
    for (const auto& key : keys) t->updateNode(key, true);
    mark_peer = std::move(t);
  }
}

void BM_MarkPeerInsertPointCloud(benchmark::State& st) {
  octomap::Pointcloud pc;
  for (const auto& p : cloud()) pc.push_back(p[0], p[1], p[2]);
  const octomap::point3d origin(3.0f, 2.5f, 1.5f);
  for (auto _ : st) {
    octomap::OcTree t(kLeaf);
    t.insertPointCloud(pc, origin);
    benchmark::DoNotOptimize(t.size());
  }
}

void BM_RaycastOurs(benchmark::State& st) {
  const auto& s = scans();
  for (auto _ : st) ray_ours = raycast_scans(s.scans, kLeaf, {}, -1.0, int(st.range(0)), "scans");
}

void BM_RaycastPeerInsertPointCloudDiscretize(benchmark::State& st) {
  const auto& s = scans();
  for (auto _ : st) {
    auto t = std::make_unique<octomap::OcTree>(kLeaf);
    for (std::size_t i = 0; i < s.scans.size(); ++i) {
      const auto& o = s.scans[i].origin;
      t->insertPointCloud(s.peer[i], octomap::point3d(o[0], o[1], o[2]), -1.0, false, true);
    }
    ray_peer = std::move(t);
  }
}

void report(const char* what, octomap::OcTree* a, octomap::OcTree* b) {
  if (!a || !b) return;
  a->prune();
  b->prune();
  const CellCounts ca = count_cells(*a), cb = count_cells(*b);
  const bool same = leaves_of(*a) == leaves_of(*b);
  std::printf("%s: ours %llu occupied / %llu free, peer %llu / %llu, identical leaves and log-odds: %s\n", what,
              (unsigned long long)ca.occupied, (unsigned long long)ca.free, (unsigned long long)cb.occupied,
              (unsigned long long)cb.free, same ? "yes" : "NO");
}

}  // namespace

BENCHMARK(BM_MarkOurs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_MarkPeerUpdateNodeUniqueKeys)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly();
BENCHMARK(BM_MarkPeerInsertPointCloud)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly();
BENCHMARK(BM_RaycastOurs)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly();
BENCHMARK(BM_RaycastPeerInsertPointCloudDiscretize)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  report("mark (1M points, 5 cm)", mark_ours.get(), mark_peer.get());
  report("raycast (50 x 20k points, 5 cm)", ray_ours.get(), ray_peer.get());
  benchmark::Shutdown();
  return 0;
}
