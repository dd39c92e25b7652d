#include "registration.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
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

namespace {
// A pose that settled away from the best one, as the doubt check weighs it.
struct Rival {
  Eigen::Isometry3d base_from_map;
  double score, distance, angle;  // kernel score; m and rad from the best
};
// At most this many close rivals are refined to see whether they come back (each costs one fine fit).
constexpr int kRivalChecks = 3;

// How far apart two base poses are: the base origin's shift and the relative rotation's angle.
void pose_distance(const Eigen::Isometry3d& a_base_from_x, const Eigen::Isometry3d& b_base_from_x, double& metres,
                   double& radians) {
  const Eigen::Isometry3d rel = a_base_from_x * b_base_from_x.inverse();
  metres = rel.translation().norm();
  radians = Eigen::AngleAxisd(rel.linear()).angle();
}

std::string describe_pose(const Eigen::Isometry3d& base_from_map) {
  const Eigen::Isometry3d p = base_from_map.inverse();
  const Eigen::Vector3d x = p.linear().col(0);
  return fmt::format("({:.3f}, {:.3f}, {:.3f}) m yaw {:.1f} deg", p.translation().x(), p.translation().y(),
                     p.translation().z(), std::atan2(x.y(), x.x()) * 180 / M_PI);
}

std::vector<Eigen::Vector3f> subset(const std::vector<Eigen::Vector3f>& pts, int n) {
  if (static_cast<int>(pts.size()) <= n) return pts;
  std::vector<std::size_t> idx(pts.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::mt19937 rng(12345);
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < n; ++i) {
    std::uniform_int_distribution<std::size_t> pick(i, idx.size() - 1);
    std::swap(idx[i], idx[pick(rng)]);
    out.push_back(pts[idx[i]]);
  }
  return out;
}
}  // namespace

void apply_mesh_preset(RegistrationOptions& opt, double mesh_error) {
  opt.map_error = mesh_error;
  opt.inlier_distance = 0.02;
  opt.max_rmse = 0.014;  // 0.7 inlier_distance, as the depth default
  opt.refine.max_distance = 0.03;
  opt.refine.loss_scale = 0.01;
  opt.refine.correlation_cell = 0.12;  // the mesh's triangle edge
  opt.support_clearance = 0.025;
  // Without the plane nothing holds the mesh's field off z, roll and pitch, and no residual shows it.
  opt.doubt_without_support = true;
  // A mesh's field is no inset (measured: it moved nothing against the truth on 2 cm meshes).
  opt.surface_inset = false;
}

double kernel_score(const KdTree& map_tree, const ModelIndex& model, const Eigen::Isometry3d& base_from_map,
                    double distance) {
  const Eigen::Isometry3f map_from_base = base_from_map.inverse().cast<float>();
  const float d2 = static_cast<float>(distance * distance);
  // A fixed stride of at most 4000 robot points: the score's noise stays far below any margin that matters.
  const auto& pts = *model.points;
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 4000);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pts.size(); i += stride, ++n) {
    const auto hit = map_tree.nearest(map_from_base * pts[i], d2);
    if (hit.index >= 0) sum += 1.0 - hit.dist2 / d2;
  }
  return sum / static_cast<double>(std::max<std::size_t>(1, n));
}

RegistrationResult register_robot(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
                                  const RegistrationOptions& opt) {
  check_cloud(map, "map cloud", false);
  check_cloud(robot, "robot cloud", true);
  auto progress = [&](double f) { if (opt.progress) opt.progress(f); };
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&clock]() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - clock).count();
    clock = now;
    return s;
  };

  double reach = 0, min_z = std::numeric_limits<double>::infinity();
  for (const auto& p : robot.points) {
    reach = std::max(reach, static_cast<double>(p.norm()));
    min_z = std::min(min_z, static_cast<double>(p.z()));
  }
  // The base's underside: what stands on the support (an arm reaching below a pedestal's top must not move it).
  if (opt.foot_height) min_z = *opt.foot_height;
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

  // The support plane, when there is one, becomes the fit's frame: z along its normal, the base's underside on
  // it. The surface itself and everything below it leave the fit (a table's points pulled the robot's underside
  // into the table), and so does the robot's underside.
  SupportPlane sp;
  if (opt.support) sp = find_support(crop, seed * Eigen::Vector3d(0, 0, min_z), opt.support_search);
  Eigen::Isometry3d plane_in_map = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Vector3f> fit_map;    // map frame
  PointCloud fit_robot;
  if (sp.found) {
    res.support = true;
    res.support_normal = sp.normal;
    res.support_offset = sp.offset;
    res.support_points = sp.points;
    Eigen::Vector3d x = seed.linear().col(0);
    x = (x - sp.normal * sp.normal.dot(x)).normalized();
    plane_in_map.linear() << x, sp.normal.cross(x), sp.normal;
    const Eigen::Vector3d o = seed.translation();
    plane_in_map.translation() = o - sp.normal * (sp.normal.dot(o) - sp.offset);
    const Eigen::Vector3f nf = sp.normal.cast<float>();
    for (const auto& p : crop)
      if (nf.dot(p) - sp.offset > opt.support_clearance) fit_map.push_back(p);
    for (std::size_t i = 0; i < robot.size(); ++i)
      if (robot.points[i].z() > min_z + opt.support_clearance) {
        fit_robot.points.push_back(robot.points[i]);
        fit_robot.normals.push_back(robot.normals[i]);
      }
    if (fit_map.size() < 100 || fit_robot.size() < 100) {
      res.failure = fmt::format("only {} map points above the surface the robot stands on (at {:.3f} m): is the "
                                "seed on the robot's base?", fit_map.size(), sp.offset);
      return res;
    }
  } else {
    fit_map = crop;
    fit_robot.points = robot.points;
    fit_robot.normals = robot.normals;
  }
  const Eigen::Isometry3d map_in_plane = plane_in_map.inverse();
  std::vector<Eigen::Vector3f> fit_plane;  // the fit's frame
  fit_plane.reserve(fit_map.size());
  const Eigen::Isometry3f mip = map_in_plane.cast<float>();
  for (const auto& p : fit_map) fit_plane.push_back(mip * p);
  KdTree plane_tree(fit_plane);
  ModelIndex model{&fit_robot.points, &fit_robot.normals, KdTree(fit_robot.points)};
  const std::vector<Eigen::Vector3f> coarse_src = subset(fit_plane, opt.coarse_points);

  // Starts, as base poses in the fit's frame; with a support, upright on it.
  auto settle = [&](Eigen::Isometry3d p) {
    if (!sp.found) return p;
    const Eigen::Vector3d x = p.linear().col(0);
    p.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation().z() = -min_z;
    return p;
  };
  const Eigen::Isometry3d seed_p = settle(map_in_plane * seed);
  std::vector<Eigen::Isometry3d> starts;
  starts.push_back(seed_p);
  for (double y : opt.yaw_restarts)
    if (std::abs(y) > 1e-9) starts.push_back(seed_p * Eigen::Isometry3d(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ())));
  std::vector<double> scores(starts.size(), 0.0);
  res.seconds_prepare = lap();
  if (opt.search) {
    SearchOptions so = opt.grid;
    so.threads = opt.threads;
    const auto cands = grid_search(fit_plane, fit_robot.points, starts, so);
    starts.clear();
    scores.clear();
    for (const auto& c : cands) {
      starts.push_back(c.base_in_map);
      scores.push_back(c.score);
    }
  }
  progress(0.2);
  res.seconds_search = lap();
  if (starts.empty()) {
    res.failure = "the grid search produced no start pose (search_radius smaller than search_step?)";
    return res;
  }
  CoarseOptions copt = opt.coarse;
  copt.threads = 1;
  copt.fix_height = sp.found && copt.upright;
  const double score_distance = opt.inlier_distance * 2;
  struct Run {
    Eigen::Isometry3d start;  // base pose in the fit's frame
    CoarseResult icp;          // base_from_plane
    double score = -1;
    double search_score = 0;
  };
  // One ICP per thread: the starts are independent, and coarse-grained work keeps the threads busy.
  const std::vector<Eigen::Vector3f> probe_src = subset(fit_plane, opt.coarse_points / 2);
  auto run_all = [&](std::vector<Run>& runs, const std::vector<Eigen::Vector3f>& src) {
#pragma omp parallel for num_threads(opt.threads) schedule(dynamic, 1)
    for (long k = 0; k < static_cast<long>(runs.size()); ++k) {
      runs[k].icp = coarse_icp(src, model, runs[k].start.inverse(), copt);
      runs[k].score = kernel_score(plane_tree, model, runs[k].icp.base_from_map, score_distance);
    }
  };
  std::vector<Run> runs(starts.size());
  for (std::size_t k = 0; k < starts.size(); ++k) runs[k] = {starts[k], {}, -1, scores[k]};
  run_all(runs, coarse_src);
  std::size_t win = 0;
  for (std::size_t k = 1; k < runs.size(); ++k)
    if (runs[k].score > runs[win].score) win = k;
  // Probes around the winner: ICP restarted a little off in x, y and yaw. Those that come back confirm its
  // basin; those that settle elsewhere are rivals it must beat.
  {
    const Eigen::Isometry3d w = runs[win].icp.base_from_map.inverse();
    std::vector<Run> probes;
    const double d = opt.probe_distance, a = opt.probe_angle;
    // Four probes, each off in position and in yaw, cover the three directions both ways.
    const double offs[4][3] = {{d, 0, a}, {-d, 0, -a}, {0, d, -a}, {0, -d, a}};
    for (const auto& o : offs) {
      Eigen::Isometry3d p = w;
      p.translation() += w.linear() * Eigen::Vector3d(o[0], o[1], 0);
      p.linear() = w.linear() * Eigen::AngleAxisd(o[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
      probes.push_back({settle(p), {}, -1, 0});
    }
    // They start near a minimum: a shorter anneal from a tighter bound does.
    CoarseOptions full = copt;
    copt.max_distance_start = std::min(copt.max_distance_start, 2 * d);
    copt.max_iterations = std::max(1, copt.max_iterations / 2);
    copt.anneal_iterations = std::max(1, copt.anneal_iterations / 2);
    run_all(probes, probe_src);
    copt = full;
    for (auto& pr : probes) runs.push_back(std::move(pr));
  }
  for (std::size_t k = 0; k < runs.size(); ++k)
    if (runs[k].score > runs[win].score) win = k;
  const Run& best = runs[win];
  const Eigen::Vector3d fwd = (seed_p.linear().transpose() * best.start.linear()).col(0);
  res.restart_yaw = std::atan2(fwd.y(), fwd.x());
  res.search_score = best.search_score;
  progress(0.8);
  res.seconds_icp = lap();
  res.starts = static_cast<int>(runs.size());
  res.coarse_iterations = best.icp.iterations;

  RefineOptions ropt = opt.refine;
  ropt.threads = opt.threads;
  if (sp.found && opt.support_prior) {
    ropt.prior = true;
    ropt.normal = sp.normal;
    ropt.up = opt.level ? Eigen::Vector3d::UnitZ() : sp.normal;
    ropt.offset = sp.offset;
    ropt.height = -min_z;
    const double cells = static_cast<double>(std::max<std::size_t>(1, sp.cells));
    // RMS horizontal distance of a disc's points from its centre: the lever arm the plane's tilt is known over.
    const double spread = std::max(0.1, opt.support_search.radius / std::sqrt(2.0));
    ropt.sigma_height = std::max(opt.support_sigma_height, sp.rms / std::sqrt(cells));
    ropt.sigma_tilt = std::max(opt.support_sigma_tilt, sp.rms / (spread * std::sqrt(cells)));
    ropt.surface_inset = opt.surface_inset;
  }
  const RefineResult fine = refine_ceres(fit_map, model, best.icp.base_from_map * map_in_plane, ropt);
  progress(0.95);
  res.base_from_map = fine.base_from_map;
  res.covariance = fine.covariance;
  res.inset = fine.inset;
  if (opt.map_error > 0) {
    // The map's own error moves robot and surroundings together; no residual shows it. Per axis, an RMS of
    // map_error over three axes; the rotation it brings, that error across the robot's reach.
    const double t2 = opt.map_error * opt.map_error / 3;
    const double rr = opt.map_error / std::max(0.2, reach);
    res.covariance.bottomRightCorner<3, 3>() += t2 * Eigen::Matrix3d::Identity();
    res.covariance.topLeftCorner<3, 3>() += rr * rr / 3 * Eigen::Matrix3d::Identity();
  }
  // The best distinct rival: farther than doubt_distance / doubt_angle and outside the fit's own 3 sigma (a
  // pose the covariance already allows is the same answer, not a rival).
  const double far_m = std::max(opt.doubt_distance, 3 * std::sqrt(res.covariance.bottomRightCorner<3, 3>().trace()));
  const double far_a = std::max(opt.doubt_angle, 3 * std::sqrt(res.covariance.topLeftCorner<3, 3>().trace()));
  res.score = best.score;
  std::vector<Rival> rivals;
  for (const auto& r : runs) {
    double dm, da;
    pose_distance(r.icp.base_from_map, best.icp.base_from_map, dm, da);
    if (dm > far_m || da > far_a) rivals.push_back({r.icp.base_from_map * map_in_plane, r.score, dm, da});
  }
  std::sort(rivals.begin(), rivals.end(), [](const Rival& a, const Rival& b) { return a.score > b.score; });
  const Rival* rival = nullptr;
  for (const auto& r : rivals) {
    if (res.score - r.score >= opt.min_margin || res.rivals_merged >= kRivalChecks) { rival = &r; break; }
    // A close call: the coarse score's kernel is two inlier distances wide, so two coarse fits a few degrees
    // apart can score alike in one basin. The fine fit started at the rival tells: back at the best pose (within
    // a third of the way that makes a rival) it is the same answer, not another one.
    const RefineResult back = refine_ceres(fit_map, model, r.base_from_map, ropt);
    double dm, da;
    pose_distance(back.base_from_map, res.base_from_map, dm, da);
    if (dm <= far_m / 3 && da <= far_a / 3) { ++res.rivals_merged; continue; }
    rival = &r;
    break;
  }
  res.rival_score = -1;
  if (rival) {
    res.rival_score = rival->score;
    res.rival_base_from_map = rival->base_from_map;
    res.rival_distance = rival->distance;
    res.rival_angle = rival->angle;
  } else {
    // Every run came back: the nearest distinct poses are the probes' starts; the best of them is the rival.
    for (const auto& r : runs) {
      double dm, da;
      pose_distance(r.start.inverse(), best.icp.base_from_map, dm, da);
      if (!(dm > far_m || da > far_a)) continue;
      const double sc = kernel_score(plane_tree, model, r.start.inverse(), score_distance);
      if (sc > res.rival_score) {
        res.rival_score = sc;
        res.rival_base_from_map = r.start.inverse() * map_in_plane;
        res.rival_distance = dm;
        res.rival_angle = da;
      }
    }
  }
  res.rival_score = std::max(0.0, res.rival_score);
  res.margin = res.score - res.rival_score;
  res.covariance_ok = fine.covariance_ok;
  res.iterations = best.icp.iterations + fine.iterations;
  res.correspondences = fine.correspondences;
  {
    KdTree map_tree(fit_map);
    score_fit(fit_map, map_tree, model, res.base_from_map, opt.inlier_distance, opt.threads, res.fitness, &res.rmse);
  }
  progress(1.0);
  res.seconds_refine = lap();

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
  std::vector<std::string> doubts;
  if (res.margin < opt.min_margin)
    doubts.push_back(fmt::format(
        "the best pose {} scores {:.3f}, a rival {:.1f} cm / {:.1f} deg away at {} scores {:.3f} (margin {:.3f} < "
        "min_margin {:.3f}); move the seed closer to the robot's base, add yaw_restarts or give scans",
        describe_pose(res.base_from_map), res.score, res.rival_distance * 100, res.rival_angle * 180 / M_PI,
        describe_pose(res.rival_base_from_map), res.rival_score, res.margin, opt.min_margin));
  if (opt.doubt_without_support && opt.support && !sp.found)
    doubts.push_back(fmt::format(
        "no surface the robot stands on was found under its base ({:.3f} m in the map, within {:.2f} m around it "
        "and {:.2f} m up or down), so nothing holds the map's error off the base's height and tilt; check the "
        "seed's height, or reference the robot in depth frames (cell_mesh_frames.yaml)",
        (seed * Eigen::Vector3d(0, 0, min_z)).z(), opt.support_search.radius, opt.support_search.search_height));
  if (!doubts.empty()) {
    res.doubtful = true;
    res.doubt = "doubtful fit: " + fmt::format("{}", fmt::join(doubts, "; and "));
  }
  return res;
}

}  // namespace cellmap::robot
