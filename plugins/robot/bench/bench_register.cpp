// Registration of the robot into synthetic cells: ours (grid search + ICP + Ceres) against PCL's
// IterativeClosestPoint (point-to-point) and IterativeClosestPointWithNormals (point-to-plane), same seeds, same
// run. One benchmark iteration registers every seed of both cells (10 each); counters give the success rate
// (within 1 cm and 0.5°) and the median time of one registration. PCL takes seconds per registration, so
// one repetition: the median is over the 20 registrations.
#include <benchmark/benchmark.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <chrono>

#include "registration.hpp"
#include "sampling.hpp"
#include "trials.hpp"

namespace rt = cellmap::robot::test;
using cellmap::PointCloud;

namespace {
constexpr int kSeedsPerCell = 10;

struct Case {
  std::shared_ptr<PointCloud> model;
  rt::Cell cell;
  std::vector<Eigen::Isometry3d> seeds[2];  // per perturbation level
  std::vector<Eigen::Vector3f> crops[2][kSeedsPerCell];
};

const double kLevels[2][2] = {{0.15, 15 * M_PI / 180}, {0.30, 30 * M_PI / 180}};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = [] {
    std::vector<Case> out;
    for (const auto& s : rt::scenarios()) {
      Case c;
      auto robot = cellmap::robot::pose_robot(
          cellmap::robot::load_urdf(s.urdf, cellmap::robot::Geometry::Collision, rt::example_packages()), s.joints);
      c.model = cellmap::robot::sample_robot(*robot, 20000, 1);
      rt::CellOptions co;
      co.base_in_map = s.base_in_map;
      c.cell = rt::make_cell(*robot, co);
      double reach = 0;
      for (const auto& p : c.model->points) reach = std::max(reach, static_cast<double>(p.norm()));
      for (int l = 0; l < 2; ++l) {
        std::mt19937_64 rng(99);
        for (int k = 0; k < kSeedsPerCell; ++k) {
          c.seeds[l].push_back(rt::perturbed_seed(s.base_in_map, rng, kLevels[l][0], kLevels[l][1]));
          // The same crop ours makes (reach + 0.4 m around the seed), handed to PCL ready-made.
          const Eigen::Vector3f centre = c.seeds[l].back().translation().cast<float>();
          for (const auto& p : c.cell.map.points)
            if ((p - centre).norm() <= reach + 0.4) c.crops[l][k].push_back(p);
        }
      }
      out.push_back(std::move(c));
    }
    return out;
  }();
  return all;
}

bool success(const Eigen::Isometry3d& base_from_map, const Eigen::Isometry3d& truth) {
  double et, er;
  rt::pose_error(base_from_map, truth, et, er);
  return et < 0.01 && er < 0.5;
}

// Success rate and the median time of one registration over all seeds of both cells.
void report(benchmark::State& state, int ok, std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  state.counters["success_rate"] = static_cast<double>(ok) / static_cast<double>(n);
  state.counters["median_ms"] = 1000.0 * (n % 2 ? seconds[n / 2] : 0.5 * (seconds[n / 2 - 1] + seconds[n / 2]));
  state.counters["registrations"] = static_cast<double>(n);
}

void BM_Ours(benchmark::State& state) {
  const int level = static_cast<int>(state.range(0));
  const auto& cs = cases();
  cellmap::robot::RegistrationOptions opt;
  opt.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    int ok = 0;
    std::vector<double> seconds;
    for (const auto& c : cs)
      for (const auto& seed : c.seeds[level]) {
        const auto t0 = std::chrono::steady_clock::now();
        const auto r = cellmap::robot::register_robot(c.cell.map, *c.model, seed, opt);
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        ok += r.ok && success(r.base_from_map, c.cell.base_in_map);
      }
    report(state, ok, seconds);
  }
}

template <class ICP, class P>
void run_pcl(benchmark::State& state, bool normals) {
  const int level = static_cast<int>(state.range(0));
  const auto& cs = cases();
  for (auto _ : state) {
    int ok = 0;
    std::vector<double> seconds;
    for (const auto& c : cs) {
      typename pcl::PointCloud<P>::Ptr target(new pcl::PointCloud<P>);
      for (std::size_t i = 0; i < c.model->size(); ++i) {
        P p;
        p.getVector3fMap() = c.model->points[i];
        if constexpr (std::is_same_v<P, pcl::PointNormal>) p.getNormalVector3fMap() = c.model->normals[i];
        target->push_back(p);
      }
      for (int k = 0; k < kSeedsPerCell; ++k) {
        typename pcl::PointCloud<P>::Ptr source(new pcl::PointCloud<P>);
        // PCL gets the crop thinned to at most 15000 points (ours uses 3000 for ICP and 20000 for Ceres):
        // the full crop only makes it slower, not more accurate.
        const auto& crop = c.crops[level][k];
        const std::size_t stride = std::max<std::size_t>(1, crop.size() / 15000);
        for (std::size_t i = 0; i < crop.size(); i += stride) {
          const Eigen::Vector3f& q = crop[i];
          P p;
          p.getVector3fMap() = q;
          if constexpr (std::is_same_v<P, pcl::PointNormal>) p.getNormalVector3fMap() = Eigen::Vector3f::UnitZ();
          source->push_back(p);
        }
        const auto t0 = std::chrono::steady_clock::now();
        ICP icp;
        icp.setInputSource(source);
        icp.setInputTarget(target);
        icp.setMaxCorrespondenceDistance(0.10);
        icp.setMaximumIterations(60);
        icp.setTransformationEpsilon(1e-10);
        icp.setEuclideanFitnessEpsilon(1e-10);
        pcl::PointCloud<P> aligned;
        icp.align(aligned, c.seeds[level][k].inverse().matrix().cast<float>());
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        Eigen::Isometry3d T(icp.getFinalTransformation().template cast<double>());
        ok += icp.hasConverged() && success(T, c.cell.base_in_map);
      }
    }
    (void)normals;
    report(state, ok, seconds);
  }
}

void BM_PclIcp(benchmark::State& state) {
  run_pcl<pcl::IterativeClosestPoint<pcl::PointXYZ, pcl::PointXYZ>, pcl::PointXYZ>(state, false);
}
void BM_PclIcpPointToPlane(benchmark::State& state) {
  run_pcl<pcl::IterativeClosestPointWithNormals<pcl::PointNormal, pcl::PointNormal>, pcl::PointNormal>(state, true);
}
}  // namespace

// Args: perturbation level (0: up to 15 cm / 15°, 1: up to 30 cm / 30°), threads (ours).
BENCHMARK(BM_Ours)->Args({0, 1})->Args({1, 1})->Args({1, 2})->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PclIcp)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PclIcpPointToPlane)->Arg(0)->Arg(1)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
