#include "registration.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "cellmap/error.hpp"
#include "rival.hpp"
#include "verdict.hpp"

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
  // A mesh's fits are judged at 1.5 deg, not 0.3: the Jaco's 0.8-1.8 deg on meshes were right against the pose the
  // mesh shows.
  opt.max_fit_turn_sigma = 2.0 * M_PI / 180.0;
  // The field is not the same at the robot and at the floor beside it: the robot's height above the support is
  // as uncertain as the field (on the corpus's 1-3 cm meshes the robot's own points put it up to 25 mm off a
  // support it does stand on, and 26-30 mm off a floor 4 cm under it).
  opt.map_error_common = false;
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

namespace {

// One registration, as the steps register_robot takes in order; each reads what the ones before it left here.
// The model index points into fit_robot_, so a Registration stays where it was made.
class Registration {
 public:
  Registration(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
               const RegistrationOptions& opt)
      : map_(map), robot_(robot), seed_(seed), opt_(opt), clock_(std::chrono::steady_clock::now()) {}
  Registration(const Registration&) = delete;
  Registration& operator=(const Registration&) = delete;

  RegistrationResult run() {
    measure_robot();
    if (!crop() || !find_fit_frame()) return res_;
    index_fit();
    make_starts();
    res_.seconds_prepare = lap();
    if (!search()) return res_;
    coarse_fits();
    probe_winner();
    take_best();
    refine();
    find_rival(runs_, win_, FitView{fit_map_, plane_tree_, model_, map_in_plane_, score_distance_}, ropt_, opt_,
               res_);
    measure_fit();
    judge_fit(res_, opt_, foot_);
    return res_;
  }

 private:
  void progress(double f) const {
    if (opt_.progress) opt_.progress(f);
  }
  // Seconds since the last lap (or the start).
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - clock_).count();
    clock_ = now;
    return s;
  }
  const CoarseRun& best() const { return runs_[win_]; }

  // How far the robot reaches from its base, where its underside is, and so how far around the seed to crop.
  void measure_robot() {
    for (const auto& p : robot_.points) {
      reach_ = std::max(reach_, static_cast<double>(p.norm()));
      min_z_ = std::min(min_z_, static_cast<double>(p.z()));
    }
    // The base's underside: what stands on the support (an arm reaching below a pedestal's top must not move it).
    if (opt_.foot_height) min_z_ = *opt_.foot_height;
    radius_ = opt_.crop_radius > 0 ? opt_.crop_radius : reach_ + opt_.crop_margin;
    foot_ = seed_ * Eigen::Vector3d(0, 0, min_z_);
    axes_ = mount_axes(seed_, opt_.support_search.max_tilt);
    take_axis(axes_.back());
  }

  // The mount's axis, and the turn of the map into the frame whose z it is (none for a robot standing upright).
  void take_axis(const Eigen::Vector3d& a) {
    axis_ = a;
    axis_in_map_ = a == Eigen::Vector3d::UnitZ()
                       ? Eigen::Matrix3d::Identity()
                       : Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
  }

  // Whether the mount's axis is gravity's (a robot standing or hanging), not a wall's or a tilted plate's.
  bool gravity_axis() const { return axis_.head<2>().norm() < 1e-9; }

  // The map points within the radius of the seed.
  bool crop() {
    const Eigen::Vector3f centre = seed_.translation().cast<float>();
    const float r2 = static_cast<float>(radius_ * radius_);
    for (const auto& p : map_.points)
      if ((p - centre).squaredNorm() <= r2) crop_.push_back(p);
    res_.crop_points = crop_.size();
    if (crop_.size() >= 100) return true;
    res_.failure = fmt::format("only {} map points within {:.2f} m of the seed: is the seed in the map's frame?",
                               crop_.size(), radius_);
    return false;
  }

  // The support plane, when there is one, becomes the fit's frame: z along its normal, the base's underside on
  // it. Without one the fit takes every point, in the map's frame, or for a robot on a wall or a tilted mount in
  // the foot's (the search and the upright ICP turn about its z, the mount's axis, not the map's).
  bool find_fit_frame() {
    if (opt_.support) {
      // Of the planes found, the widest: a search along the wrong axis cuts a strip of a plane, or of something
      // else near the foot (a 30-degree mount's gravity search, an upright robot's seed tilted by hand).
      Eigen::Vector3d chosen = axes_.back();
      for (const auto& a : axes_) {
        take_axis(a);
        const SupportPlane sp = find_support(crop_, foot_, axis_in_map_.transpose(), opt_.support_search);
        if (sp.found && (!sp_.found || sp.cells > sp_.cells)) sp_ = sp, chosen = a;
      }
      take_axis(chosen);
    }
    if (!sp_.found) {
      if (!gravity_axis()) {
        plane_in_map_.linear() = axis_in_map_;
        plane_in_map_.translation() = foot_;
      }
      fit_map_ = crop_;
      fit_robot_.points = robot_.points;
      fit_robot_.normals = robot_.normals;
      return true;
    }
    res_.support = true;
    res_.support_normal = sp_.normal;
    res_.support_offset = sp_.offset;
    res_.support_points = sp_.points;
    Eigen::Vector3d x = seed_.linear().col(0);
    x = (x - sp_.normal * sp_.normal.dot(x)).normalized();
    plane_in_map_.linear() << x, sp_.normal.cross(x), sp_.normal;
    const Eigen::Vector3d o = seed_.translation();
    plane_in_map_.translation() = o - sp_.normal * (sp_.normal.dot(o) - sp_.offset);
    return keep_above_support();
  }

  // The surface itself and everything below it leave the fit (a table's points pulled the robot's underside into
  // the table), and so does the robot's underside.
  bool keep_above_support() {
    const Eigen::Vector3f nf = sp_.normal.cast<float>();
    for (const auto& p : crop_)
      if (nf.dot(p) - sp_.offset > opt_.support_clearance) fit_map_.push_back(p);
    for (std::size_t i = 0; i < robot_.size(); ++i)
      if (robot_.points[i].z() > min_z_ + opt_.support_clearance) {
        fit_robot_.points.push_back(robot_.points[i]);
        fit_robot_.normals.push_back(robot_.normals[i]);
      }
    if (fit_map_.size() >= 100 && fit_robot_.size() >= 100) return true;
    res_.failure = fmt::format("only {} map points above the surface the robot stands on (at {:.3f} m): is the "
                               "seed on the robot's base?", fit_map_.size(), sp_.offset);
    return false;
  }

  // The fit's map points in its frame, the trees the scores look them and the robot up in, and the coarse ICP's
  // subset of them.
  void index_fit() {
    map_in_plane_ = plane_in_map_.inverse();
    fit_plane_.reserve(fit_map_.size());
    const Eigen::Isometry3f mip = map_in_plane_.cast<float>();
    for (const auto& p : fit_map_) fit_plane_.push_back(mip * p);
    plane_tree_ = KdTree(fit_plane_);
    model_ = ModelIndex{&fit_robot_.points, &fit_robot_.normals, KdTree(fit_robot_.points)};
    coarse_src_ = subset(fit_plane_, opt_.coarse_points);
  }

  // A start as the fit takes it: with a support, upright on it (its yaw kept).
  Eigen::Isometry3d settle(Eigen::Isometry3d p) const {
    if (!sp_.found) return p;
    const Eigen::Vector3d x = p.linear().col(0);
    p.linear() = Eigen::AngleAxisd(std::atan2(x.y(), x.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation().z() = -min_z_;
    return p;
  }

  // The seed and its yaw restarts, as base poses in the fit's frame.
  void make_starts() {
    seed_p_ = settle(map_in_plane_ * seed_);
    starts_.push_back(seed_p_);
    for (double y : opt_.yaw_restarts)
      if (std::abs(y) > 1e-9)
        starts_.push_back(seed_p_ * Eigen::Isometry3d(Eigen::AngleAxisd(y, Eigen::Vector3d::UnitZ())));
    scores_.assign(starts_.size(), 0.0);
  }

  // The grid search around the starts: its best poses become the starts.
  bool search() {
    if (opt_.search) {
      SearchOptions so = opt_.grid;
      so.threads = opt_.threads;
      const auto cands = grid_search(fit_plane_, fit_robot_.points, starts_, so);
      starts_.clear();
      scores_.clear();
      for (const auto& c : cands) {
        starts_.push_back(c.base_in_map);
        scores_.push_back(c.score);
      }
    }
    progress(0.2);
    res_.seconds_search = lap();
    if (!starts_.empty()) return true;
    res_.failure = "the grid search produced no start pose (search_radius smaller than search_step?)";
    return false;
  }

  // One ICP per thread: the starts are independent, and coarse-grained work keeps the threads busy.
  void run_all(std::vector<CoarseRun>& runs, const std::vector<Eigen::Vector3f>& src, const CoarseOptions& copt) const {
#pragma omp parallel for num_threads(opt_.threads) schedule(dynamic, 1)
    for (long k = 0; k < static_cast<long>(runs.size()); ++k) {
      runs[k].icp = coarse_icp(src, model_, runs[k].start.inverse(), copt);
      runs[k].score = kernel_score(plane_tree_, model_, runs[k].icp.base_from_map, score_distance_);
    }
  }

  // Coarse ICP from every start; the winner scores best (the first of equal scores).
  void coarse_fits() {
    copt_ = opt_.coarse;
    copt_.threads = 1;
    copt_.fix_height = sp_.found && copt_.upright;
    score_distance_ = opt_.inlier_distance * 2;
    probe_src_ = subset(fit_plane_, opt_.coarse_points / 2);
    runs_.resize(starts_.size());
    for (std::size_t k = 0; k < starts_.size(); ++k) runs_[k] = {starts_[k], {}, -1, scores_[k]};
    run_all(runs_, coarse_src_, copt_);
    for (std::size_t k = 1; k < runs_.size(); ++k)
      if (runs_[k].score > runs_[win_].score) win_ = k;
  }

  // Probes around the winner: ICP restarted a little off in x, y and yaw. Those that come back confirm its
  // basin; those that settle elsewhere are rivals it must beat.
  void probe_winner() {
    const Eigen::Isometry3d w = best().icp.base_from_map.inverse();
    std::vector<CoarseRun> probes;
    const double d = opt_.probe_distance, a = opt_.probe_angle;
    // Four probes, each off in position and in yaw, cover the three directions both ways.
    const double offs[4][3] = {{d, 0, a}, {-d, 0, -a}, {0, d, -a}, {0, -d, a}};
    for (const auto& o : offs) {
      Eigen::Isometry3d p = w;
      p.translation() += w.linear() * Eigen::Vector3d(o[0], o[1], 0);
      p.linear() = w.linear() * Eigen::AngleAxisd(o[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
      probes.push_back({settle(p), {}, -1, 0});
    }
    // They start near a minimum: a shorter anneal from a tighter bound does.
    CoarseOptions near = copt_;
    near.max_distance_start = std::min(near.max_distance_start, 2 * d);
    near.max_iterations = std::max(1, near.max_iterations / 2);
    near.anneal_iterations = std::max(1, near.anneal_iterations / 2);
    run_all(probes, probe_src_, near);
    for (auto& pr : probes) runs_.push_back(std::move(pr));
  }

  // The best of the coarse runs and the probes: where the fine fit starts.
  void take_best() {
    for (std::size_t k = 0; k < runs_.size(); ++k)
      if (runs_[k].score > runs_[win_].score) win_ = k;
    const Eigen::Vector3d fwd = (seed_p_.linear().transpose() * best().start.linear()).col(0);
    res_.restart_yaw = std::atan2(fwd.y(), fwd.x());
    res_.search_score = best().search_score;
    progress(0.8);
    res_.seconds_icp = lap();
    res_.starts = static_cast<int>(runs_.size());
    res_.coarse_iterations = best().icp.iterations;
  }

  // The fine fit's options: with a support (and support_prior), the plane holds z, roll and pitch to within
  // what its points tell.
  RefineOptions refine_options() const {
    RefineOptions ropt = opt_.refine;
    ropt.threads = opt_.threads;
    if (!(sp_.found && opt_.support_prior)) return ropt;
    ropt.prior = true;
    ropt.normal = sp_.normal;
    // A wall or a tilted mount has no gravity to be level with: its plane is all there is.
    ropt.up = opt_.level && gravity_axis() ? axis_ : sp_.normal;
    ropt.offset = sp_.offset;
    ropt.height = -min_z_;
    const double cells = static_cast<double>(std::max<std::size_t>(1, sp_.cells));
    // RMS horizontal distance of a disc's points from its centre: the lever arm the plane's tilt is known over.
    const double spread = std::max(0.1, opt_.support_search.radius / std::sqrt(2.0));
    ropt.sigma_height = std::max(opt_.support_sigma_height, sp_.rms / std::sqrt(cells));
    ropt.sigma_tilt = std::max(opt_.support_sigma_tilt, sp_.rms / (spread * std::sqrt(cells)));
    ropt.surface_inset = opt_.surface_inset;
    return ropt;
  }

  // The fine fit from the best coarse pose, in the map's frame; its covariance with the map's own error added.
  void refine() {
    ropt_ = refine_options();
    fine_ = refine_ceres(fit_map_, model_, best().icp.base_from_map * map_in_plane_, ropt_);
    progress(0.95);
    res_.base_from_map = fine_.base_from_map;
    res_.covariance = fine_.covariance;
    res_.inset = fine_.inset;
    if (ropt_.prior) check_support_gap();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> turn(fine_.covariance.topLeftCorner<3, 3>());
    if (turn.info() == Eigen::Success) {  // eigenvalues ascending
      res_.fit_turn_sigma = std::sqrt(std::max(0.0, turn.eigenvalues()(2)));
      res_.fit_turn_axis = turn.eigenvectors().col(2);
    }
    if (opt_.map_error > 0) {
      // The map's own error moves robot and surroundings together; no residual shows it. Per axis, an RMS of
      // map_error over three axes; the rotation it brings, that error across the robot's reach.
      const double t2 = opt_.map_error * opt_.map_error / 3;
      const double rr = opt_.map_error / std::max(0.2, reach_);
      res_.covariance.bottomRightCorner<3, 3>() += t2 * Eigen::Matrix3d::Identity();
      res_.covariance.topLeftCorner<3, 3>() += rr * rr / 3 * Eigen::Matrix3d::Identity();
    }
  }

  // The base's height above the support along its normal, in the map, for a base_from_map.
  double height_above_support(const Eigen::Isometry3d& base_from_map) const {
    return sp_.normal.dot(base_from_map.inverse().translation()) - sp_.offset;
  }

  // The same fine fit from the prior's pose with the prior left out: what the robot's own points say of its
  // height. Where they say it stands off the surface, the fit without it is the fit (and so for the rivals').
  void check_support_gap() {
    RefineOptions alone = ropt_;
    alone.prior = false;
    alone.surface_inset = false;
    RefineResult free = refine_ceres(fit_map_, model_, fine_.base_from_map, alone);
    if (!free.covariance_ok) return;  // the robot's points alone do not pin its pose: the support stays
    res_.support_gap = height_above_support(free.base_from_map) - height_above_support(fine_.base_from_map);
    // The base origin is o = -R^T t; with R <- exp(w) R and t <- t + dt (the covariance's tangent, base frame) its
    // height n.o moves by w.(t x n_b) - n_b.dt, n_b = R n. The map's origin may lie metres from the robot (a
    // headset's world starts where its app did), so the turn's lever arm and its correlation with t both count.
    const Eigen::Vector3d n_base = free.base_from_map.linear() * sp_.normal;
    Eigen::Matrix<double, 6, 1> J;
    J << free.base_from_map.translation().cross(n_base), -n_base;
    const double field = opt_.map_error_common ? 0.0 : opt_.map_error;
    res_.support_gap_sigma = std::sqrt(std::max(0.0, J.dot(free.covariance * J)) + field * field);
    const double gap = std::abs(res_.support_gap);
    if (gap <= opt_.max_support_gap || gap <= opt_.max_support_gap_sigmas * res_.support_gap_sigma) return;
    res_.support_left_out = true;
    res_.support = false;
    ropt_ = alone;
    fine_ = std::move(free);
    res_.base_from_map = fine_.base_from_map;
    res_.covariance = fine_.covariance;
    res_.inset = 0;
  }

  // The fit's figures at the fine pose: fitness and RMSE over the points it was fitted to.
  void measure_fit() {
    res_.covariance_ok = fine_.covariance_ok;
    res_.iterations = best().icp.iterations + fine_.iterations;
    res_.correspondences = fine_.correspondences;
    {
      KdTree map_tree(fit_map_);
      score_fit(fit_map_, map_tree, model_, res_.base_from_map, opt_.inlier_distance, opt_.threads, res_.fitness,
                &res_.rmse);
    }
    progress(1.0);
    res_.seconds_refine = lap();
  }

  const PointCloud& map_;
  const PointCloud& robot_;
  const Eigen::Isometry3d& seed_;
  const RegistrationOptions& opt_;
  std::chrono::steady_clock::time_point clock_;
  RegistrationResult res_;
  double reach_ = 0, min_z_ = std::numeric_limits<double>::infinity(), radius_ = 0;
  Eigen::Vector3d foot_;                // the seed's base underside, map frame
  std::vector<Eigen::Vector3d> axes_;   // the mount's axes to try (mount_axes), map frame
  Eigen::Vector3d axis_;                // the one taken
  Eigen::Matrix3d axis_in_map_;         // a frame whose z is axis_, in the map
  std::vector<Eigen::Vector3f> crop_;   // map frame
  SupportPlane sp_;
  Eigen::Isometry3d plane_in_map_ = Eigen::Isometry3d::Identity(), map_in_plane_;
  std::vector<Eigen::Vector3f> fit_map_;    // map frame
  PointCloud fit_robot_;
  std::vector<Eigen::Vector3f> fit_plane_;  // the fit's frame
  KdTree plane_tree_;
  ModelIndex model_;
  std::vector<Eigen::Vector3f> coarse_src_, probe_src_;
  Eigen::Isometry3d seed_p_;                // the seed in the fit's frame, settled
  std::vector<Eigen::Isometry3d> starts_;   // base poses in the fit's frame
  std::vector<double> scores_;              // their grid scores
  CoarseOptions copt_;
  double score_distance_ = 0;
  std::vector<CoarseRun> runs_;
  std::size_t win_ = 0;
  RefineOptions ropt_;
  RefineResult fine_;
};

}  // namespace

RegistrationResult register_robot(const PointCloud& map, const PointCloud& robot, const Eigen::Isometry3d& seed,
                                  const RegistrationOptions& opt) {
  check_cloud(map, "map cloud", false);
  check_cloud(robot, "robot cloud", true);
  return Registration(map, robot, seed, opt).run();
}

}  // namespace cellmap::robot
