#include "registration.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "cellmap/error.hpp"


namespace cellmap::robot {

namespace {
void check_cloud(const PointCloud& c, const std::string& what, bool need_normals) {
  c.check_consistent(what);
  if (c.empty()) throw Error(what + ": cloud is empty");
  if (need_normals && !c.has_normals()) throw Error(what + ": cloud has no normals (use robot.model's cloud)");
  for (std::size_t i = 0; i < c.size(); ++i)
    if (!c.points[i].allFinite() || (need_normals && !c.normals[i].allFinite()))
      throw Error(fmt::format("{}: point {} is not finite", what, i));
}
}  // namespace

void score_fit(const std::vector<Eigen::Vector3f>& crop, const KdTree& crop_tree, const ModelIndex& model,
               const Eigen::Isometry3d& base_from_map, double inlier_distance, int threads, double& fitness,
               double* rmse) {
  const float d2 = static_cast<float>(inlier_distance * inlier_distance);
  const Eigen::Isometry3f map_from_base = base_from_map.inverse().cast<float>();
  const Eigen::Isometry3f bfm = base_from_map.cast<float>();
  const auto& mp = *model.points;
  long covered = 0;
#pragma omp parallel for num_threads(threads) reduction(+ : covered) schedule(static)
  for (long i = 0; i < static_cast<long>(mp.size()); ++i)
    if (crop_tree.nearest(map_from_base * mp[i], d2).index >= 0) ++covered;
  fitness = static_cast<double>(covered) / static_cast<double>(mp.size());
  if (!rmse) return;
  double ss = 0;
  long m = 0;
#pragma omp parallel for num_threads(threads) reduction(+ : ss, m) schedule(static)
  for (long i = 0; i < static_cast<long>(crop.size()); ++i) {
    const Eigen::Vector3f x = bfm * crop[i];
    const auto hit = model.tree.nearest(x, d2);
    if (hit.index < 0) continue;
    const double r = (*model.normals)[hit.index].dot(x - mp[hit.index]);
    ss += r * r;
    ++m;
  }
  *rmse = m > 0 ? std::sqrt(ss / static_cast<double>(m)) : std::numeric_limits<double>::infinity();
}

RegistrationResult register_robot(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
                                  const RegistrationOptions& opt) {
  check_cloud(map, "map cloud", false);
  check_cloud(robot, "robot cloud", true);
  auto progress = [&](double f) { if (opt.progress) opt.progress(f); };

  ModelIndex model{&robot.points, &robot.normals, KdTree(robot.points)};
  double reach = 0;
  for (const auto& p : robot.points) reach = std::max(reach, static_cast<double>(p.norm()));
  const double radius = opt.crop_radius > 0 ? opt.crop_radius : reach + opt.crop_margin;

  RegistrationResult res;
  std::vector<Eigen::Vector3f> crop;
  const Eigen::Vector3f centre = seed.translation().cast<float>();
  const float r2 = static_cast<float>(radius * radius);
  for (const auto& p : map.points)
    if ((p - centre).squaredNorm() <= r2) crop.push_back(p);
  res.crop_points = crop.size();
  if (crop.size() < 100) {
    res.failure = fmt::format("only {} map points within {:.2f} m of the seed: is the seed in the map's frame?",
                              crop.size(), radius);
    return res;
  }
  KdTree crop_tree(crop);

  std::vector<Eigen::Vector3f> coarse_src;
  if (static_cast<int>(crop.size()) <= opt.coarse_points) {
    coarse_src = crop;
  } else {
    std::vector<std::size_t> idx(crop.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::mt19937 rng(12345);
    for (int i = 0; i < opt.coarse_points; ++i) {
      std::uniform_int_distribution<std::size_t> pick(i, idx.size() - 1);
      std::swap(idx[i], idx[pick(rng)]);
      coarse_src.push_back(crop[idx[i]]);
    }
  }

  std::vector<Eigen::Isometry3d> starts;
  starts.push_back(seed);
  for (double y : opt.yaw_restarts)
    if (std::abs(y) > 1e-9) starts.push_back(seed * Eigen::Isometry3d(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ())));
  std::vector<double> scores(starts.size(), 0.0);
  if (opt.search) {
    SearchOptions so = opt.grid;
    so.threads = opt.threads;
    const auto cands = grid_search(crop, robot.points, starts, so);
    starts.clear();
    scores.clear();
    for (const auto& c : cands) {
      starts.push_back(c.base_in_map);
      scores.push_back(c.score);
    }
  }
  progress(0.2);
  if (starts.empty()) {
    res.failure = "the grid search produced no start pose (search_radius smaller than search_step?)";
    return res;
  }
  CoarseOptions copt = opt.coarse;
  copt.threads = 1;
  // One ICP per thread: the starts are independent, and coarse-grained work keeps the threads busy.
  std::vector<CoarseResult> runs(starts.size());
  std::vector<double> fits(starts.size(), -1);
#pragma omp parallel for num_threads(opt.threads) schedule(dynamic, 1)
  for (long k = 0; k < static_cast<long>(starts.size()); ++k) {
    runs[k] = coarse_icp(coarse_src, model, starts[k].inverse(), copt);
    score_fit(crop, crop_tree, model, runs[k].base_from_map, opt.inlier_distance * 2, 1, fits[k], nullptr);
  }
  std::size_t win = 0;
  for (std::size_t k = 1; k < starts.size(); ++k)
    if (fits[k] > fits[win]) win = k;
  const CoarseResult best = runs.at(win);
  const Eigen::Vector3d fwd = (seed.linear().transpose() * starts[win].linear()).col(0);
  res.restart_yaw = std::atan2(fwd.y(), fwd.x());
  res.search_score = scores[win];
  progress(0.8);
  res.starts = static_cast<int>(starts.size());
  res.coarse_iterations = best.iterations;

  RefineOptions ropt = opt.refine;
  ropt.threads = opt.threads;
  const RefineResult fine = refine_ceres(crop, model, best.base_from_map, ropt);
  progress(0.95);
  res.base_from_map = fine.base_from_map;
  res.covariance = fine.covariance;
  res.covariance_ok = fine.covariance_ok;
  res.iterations = best.iterations + fine.iterations;
  res.correspondences = fine.correspondences;
  score_fit(crop, crop_tree, model, res.base_from_map, opt.inlier_distance, opt.threads, res.fitness, &res.rmse);
  progress(1.0);

  if (res.fitness < opt.min_fitness)
    res.failure = fmt::format("poor fit: inlier ratio {:.3f} is below min_fitness {:.3f} (rmse {:.4f} m); "
                              "move the seed closer to the robot's base or add yaw_restarts",
                              res.fitness, opt.min_fitness, res.rmse);
  else if (!(res.rmse <= opt.max_rmse))
    res.failure = fmt::format("poor fit: rmse {:.4f} m is above max_rmse {:.4f} m (inlier ratio {:.3f})", res.rmse,
                              opt.max_rmse, res.fitness);
  else if (!fine.covariance_ok)
    res.failure = "the fit is degenerate: Ceres could not estimate the pose covariance";
  res.ok = res.failure.empty();
  return res;
}

}  // namespace cellmap::robot
