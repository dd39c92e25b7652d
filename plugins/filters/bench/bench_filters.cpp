// Ours against PCL and Open3D on the same generated room cloud, in one run. Each case runs once per repetition
// (PCL's MLS on 2M points takes tens of seconds), three repetitions; the summary prints medians and our ratio
// against the faster peer.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include <benchmark/benchmark.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/mls.h>
#ifdef CELLMAP_BENCH_OPEN3D
#include <open3d/geometry/PointCloud.h>
#endif

#include "mls.hpp"
#include "planes.hpp"
#include "radius_outlier.hpp"
#include "room_cloud.hpp"
#include "voxel_grid.hpp"

using namespace cellmap;
using namespace cellmap::filters;

namespace {

constexpr int kThreads = 2;

struct Data {
  PointCloud ours;
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl{new pcl::PointCloud<pcl::PointXYZ>};
#ifdef CELLMAP_BENCH_OPEN3D
  open3d::geometry::PointCloud o3d;
#endif
};

const Data& data() {
  static const Data d = [] {
    Data d;
    const char* env = std::getenv("CELLMAP_BENCH_POINTS");
    d.ours.points = bench::room_cloud(env ? std::strtoul(env, nullptr, 10) : 2000000);
    for (const auto& p : d.ours.points) {
      d.pcl->push_back({p.x(), p.y(), p.z()});
#ifdef CELLMAP_BENCH_OPEN3D
      d.o3d.points_.push_back(p.cast<double>());
#endif
    }
    return d;
  }();
  return d;
}

void voxel_ours(benchmark::State& s) {
  for (auto _ : s) s.counters["out"] = voxel_grid(data().ours, {0.01, false, 1, kThreads}).size();
}
void voxel_ours1(benchmark::State& s) {
  for (auto _ : s) s.counters["out"] = voxel_grid(data().ours, {0.01, false, 1, 1}).size();
}
void voxel_pcl(benchmark::State& s) {
  for (auto _ : s) {
    pcl::VoxelGrid<pcl::PointXYZ> vg;
    vg.setInputCloud(data().pcl);
    vg.setLeafSize(0.01f, 0.01f, 0.01f);
    pcl::PointCloud<pcl::PointXYZ> out;
    vg.filter(out);
    s.counters["out"] = out.size();
  }
}
void radius_ours(benchmark::State& s) {
  for (auto _ : s) {
    const auto keep = radius_outlier_keep(data().ours.points, {0.05, 9, kThreads});
    s.counters["out"] = std::count(keep.begin(), keep.end(), 1);
  }
}
void radius_pcl(benchmark::State& s) {
  for (auto _ : s) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> ror;
    ror.setInputCloud(data().pcl);
    ror.setRadiusSearch(0.05);
    ror.setMinNeighborsInRadius(9);
    pcl::Indices out;
    ror.filter(out);
    s.counters["out"] = out.size();
  }
}
void mls_ours(benchmark::State& s) {
  for (auto _ : s) s.counters["out"] = mls_smooth(data().ours, {0.03, 2, false, kThreads}).cloud.size();
}
void mls_ours1(benchmark::State& s) {
  for (auto _ : s) s.counters["out"] = mls_smooth(data().ours, {0.03, 2, false, 1}).cloud.size();
}
void mls_pcl(benchmark::State& s) {
  for (auto _ : s) {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
    mls.setInputCloud(data().pcl);
    mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
    mls.setSearchRadius(0.03);
    mls.setPolynomialOrder(2);
    mls.setNumberOfThreads(kThreads);
    pcl::PointCloud<pcl::PointXYZ> out;
    mls.process(out);
    s.counters["out"] = out.size();
  }
}
void plane_ours(benchmark::State& s) {
  PlanesOptions o;
  o.distance = 0.01;
  o.iterations = 1000;
  o.min_inliers = 3;
  o.threads = kThreads;
  for (auto _ : s) s.counters["inliers"] = detect_planes(data().ours.points, o).at(0).inliers;
}
void plane_pcl(benchmark::State& s) {
  for (auto _ : s) {
    pcl::SACSegmentation<pcl::PointXYZ> seg;
    seg.setOptimizeCoefficients(true);
    seg.setModelType(pcl::SACMODEL_PLANE);
    seg.setMethodType(pcl::SAC_RANSAC);
    seg.setDistanceThreshold(0.01);
    seg.setMaxIterations(1000);
    seg.setNumberOfThreads(kThreads);
    seg.setInputCloud(data().pcl);
    pcl::PointIndices idx;
    pcl::ModelCoefficients c;
    seg.segment(idx, c);
    s.counters["inliers"] = idx.indices.size();
  }
}
#ifdef CELLMAP_BENCH_OPEN3D
void voxel_open3d(benchmark::State& s) {
  for (auto _ : s) s.counters["out"] = data().o3d.VoxelDownSample(0.01)->points_.size();
}
void radius_open3d(benchmark::State& s) {
  // Open3D counts the point itself: 10 means 9 others.
  for (auto _ : s) s.counters["out"] = std::get<1>(data().o3d.RemoveRadiusOutliers(10, 0.05)).size();
}
void plane_open3d(benchmark::State& s) {
  for (auto _ : s) s.counters["inliers"] = std::get<1>(data().o3d.SegmentPlane(0.01, 3, 1000)).size();
}
#endif

// Collects every repetition's time so the summary can take medians.
class Collector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, std::vector<double>> seconds;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration)
        seconds[r.run_name.function_name].push_back(r.real_accumulated_time / static_cast<double>(r.iterations));
    ConsoleReporter::ReportRuns(runs);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? NAN : v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  // CELLMAP_BENCH_REPS: more repetitions for steadier medians on a loaded machine.
  const char* reps_env = std::getenv("CELLMAP_BENCH_REPS");
  const int reps = reps_env ? std::max(1, std::atoi(reps_env)) : 3;
  // The voxel rows take a fraction of a second each, and their times (ours and the peers') move most with the
  // state of the heap between runs: they get at least 9 repetitions.
  const auto reg = [reps](const char* name, void (*fn)(benchmark::State&)) {
    const int n = std::string(name).rfind("voxel/", 0) == 0 ? std::max(reps, 9) : reps;
    benchmark::RegisterBenchmark(name, fn)->Iterations(1)->Repetitions(n)->Unit(benchmark::kMillisecond)->UseRealTime();
  };
  reg("voxel/ours", voxel_ours);
  reg("voxel/ours1", voxel_ours1);
  reg("voxel/pcl", voxel_pcl);
  reg("radius/ours", radius_ours);
  reg("radius/pcl", radius_pcl);
  reg("mls/ours", mls_ours);
  reg("mls/ours1", mls_ours1);
  reg("mls/pcl", mls_pcl);
  reg("plane/ours", plane_ours);
  reg("plane/pcl", plane_pcl);
#ifdef CELLMAP_BENCH_OPEN3D
  reg("voxel/open3d", voxel_open3d);
  reg("radius/open3d", radius_open3d);
  reg("plane/open3d", plane_open3d);
#endif
  benchmark::Initialize(&argc, argv);
  data();
  Collector rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  std::printf("\n%zu points, %d threads for every library that has them; medians of %d single runs (voxel: %d)\n",
              data().ours.size(), kThreads, reps, std::max(reps, 9));
  // "ours 1t": our filter on one thread (voxel grid and MLS), against the same peers.
  std::printf("%-8s %10s %10s %10s %18s %10s %14s\n", "filter", "ours s", "pcl s", "open3d s", "peer / ours", "ours 1t s",
              "peer / ours 1t");
  for (const char* f : {"voxel", "radius", "mls", "plane"}) {
    const auto get = [&](const char* who) {
      auto it = rep.seconds.find(std::string(f) + "/" + who);
      return it == rep.seconds.end() ? NAN : median(it->second);
    };
    const double ours = get("ours"), ours1 = get("ours1"), pcl = get("pcl"), o3d = get("open3d");
    const double peer = std::isnan(o3d) ? pcl : std::isnan(pcl) ? o3d : std::min(pcl, o3d);
    std::printf("%-8s %10.3f %10.3f %10.3f %17.1fx %10.3f %13.1fx\n", f, ours, pcl, o3d, peer / ours, ours1,
                peer / ours1);
  }
  return 0;
}
