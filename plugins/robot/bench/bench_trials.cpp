// The registration trial matrix of issue 11: robots x maps x seed offsets, each trial classified as
// accepted-and-right, accepted-and-wrong or refused, with the 3-sigma coverage of the accepted trials and the
// median registration time; PCL's point-to-plane ICP from the same seeds as the peer. Not a timed test: run it
// by hand (a subset with the options below on a busy machine).
//
//   bench_robot_trials [--robots ur5,panda,cellbot,slender] [--maps raw,mesh1,mesh2,mesh5] [--levels 10,20,30]
//                      [--seeds 10] [--pcl 2] [--frames 60] [--fields 5] [--threads 1] [--verbose]
//                      [--variants base,no-inset]   (each trial once per variant; no-inset: the refinement
//                      without the surface inset)
//                      [--no-support] [--no-prior] [--tilted]   [--no-range-bias]   (ablations: no support
//                      plane, plane only in the search, tilt prior along the plane instead of gravity; the raw-depth
//                      map without the sensor's range bias)   [--no-calibration]   (the raw-depth map without
//                      the floor's range calibration, as before it existed)
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/registration/icp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "registration.hpp"
#include "sampling.hpp"
#include "sim_maps.hpp"
#include "trials.hpp"

namespace rt = cellmap::robot::test;
namespace rb = cellmap::robot::bench;
using cellmap::PointCloud;

namespace {
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, ',');) out.push_back(x);
  return out;
}

struct RobotCase {
  std::string name;
  std::filesystem::path urdf;
  std::map<std::string, double> joints;
};

std::vector<RobotCase> robot_cases() {
  const std::filesystem::path src = std::getenv("CELLMAP_SOURCE_DIR") ? std::getenv("CELLMAP_SOURCE_DIR") : ".";
  return {
      {"ur5", rt::ur5_urdf(),
       {{"shoulder_pan_joint", 0.4}, {"shoulder_lift_joint", -1.3}, {"elbow_joint", 1.4}, {"wrist_1_joint", -1.6},
        {"wrist_2_joint", -1.57}, {"wrist_3_joint", 0.3}}},
      {"panda", rt::panda_urdf(),
       {{"panda_joint1", 0.2}, {"panda_joint2", -0.4}, {"panda_joint4", -2.2}, {"panda_joint6", 1.9},
        {"panda_joint7", 0.8}, {"panda_finger_joint1", 0.03}}},
      {"cellbot", src / "graphs/robots/cellbot/cellbot.urdf",
       {{"shoulder_lift_joint", -1.2}, {"elbow_joint", 1.0}, {"wrist_1_joint", -0.9}, {"wrist_2_joint", 0.4}}},
      {"slender", src / "plugins/robot/bench/slender_arm.urdf", {{"pan", 0.3}, {"lift", 0.5}, {"elbow", 0.9}}},
  };
}

struct MapCase {
  std::string name;
  double mesh_error;  // m
  bool mesh;          // else raw depth
};

// What "right" means per map (the bounds); the 5 cm meshes carry the robot itself several cm off, so
// their bound only classifies, it is no goal.
void bounds(const MapCase& m, double& metres, double& degrees) {
  if (!m.mesh) { metres = 0.005; degrees = 0.3; }
  else if (m.mesh_error <= 0.021) { metres = 0.015; degrees = 1.5; }
  else { metres = 0.05; degrees = 5; }
}

cellmap::robot::RegistrationOptions options_for(const MapCase& m, int threads) {
  cellmap::robot::RegistrationOptions o;
  o.threads = threads;
  if (m.mesh) cellmap::robot::apply_mesh_preset(o, m.mesh_error);
  return o;
}

// The stand's top in the cell (sim_maps.cpp's cell): the support plane's true height.
constexpr double kStandTop = 0.7;

struct Tally {
  int right = 0, wrong = 0, refused = 0, covered = 0, pcl_right = 0, pcl_runs = 0;
  int map_right = 0;            // accepted and within the bounds of the pose the map itself shows
  double worst_map_t = 0, worst_map_r = 0;
  std::vector<double> seconds, pcl_seconds;
  double worst_t = 0, worst_r = 0;  // worst accepted error
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

Eigen::Isometry3d pcl_icp(const std::vector<Eigen::Vector3f>& crop, const PointCloud& model,
                          const Eigen::Isometry3d& seed) {
  using P = pcl::PointNormal;
  pcl::PointCloud<P>::Ptr target(new pcl::PointCloud<P>), source(new pcl::PointCloud<P>);
  for (std::size_t i = 0; i < model.size(); ++i) {
    P p;
    p.getVector3fMap() = model.points[i];
    p.getNormalVector3fMap() = model.normals[i];
    target->push_back(p);
  }
  const std::size_t stride = std::max<std::size_t>(1, crop.size() / 15000);
  for (std::size_t i = 0; i < crop.size(); i += stride) {
    P p;
    p.getVector3fMap() = crop[i];
    p.getNormalVector3fMap() = Eigen::Vector3f::UnitZ();
    source->push_back(p);
  }
  pcl::IterativeClosestPointWithNormals<P, P> icp;
  icp.setInputSource(source);
  icp.setInputTarget(target);
  icp.setMaxCorrespondenceDistance(0.10);
  icp.setMaximumIterations(60);
  pcl::PointCloud<P> aligned;
  icp.align(aligned, seed.inverse().matrix().cast<float>());
  return Eigen::Isometry3d(icp.getFinalTransformation().cast<double>());
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> robots = {"ur5", "panda", "cellbot", "slender"}, maps = {"raw", "mesh1", "mesh2", "mesh5"};
  std::vector<int> levels = {10, 20, 30};
  std::vector<std::string> variants = {"base"};
  int seeds = 10, pcl_seeds = 2, frames = 60, threads = 1, fields = 5;
  bool verbose = false, no_support = false, no_prior = false, tilted = false, no_bias = false,
       no_calibration = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", a.c_str()); std::exit(2); }
      return argv[++i];
    };
    if (a == "--robots") robots = split(next());
    else if (a == "--maps") maps = split(next());
    else if (a == "--levels") { levels.clear(); for (auto& s : split(next())) levels.push_back(std::stoi(s)); }
    else if (a == "--variants") variants = split(next());
    else if (a == "--seeds") seeds = std::stoi(next());
    else if (a == "--pcl") pcl_seeds = std::stoi(next());
    else if (a == "--frames") frames = std::stoi(next());
    else if (a == "--fields") fields = std::stoi(next());
    else if (a == "--threads") threads = std::stoi(next());
    else if (a == "--verbose") verbose = true;
    else if (a == "--no-support") no_support = true;
    else if (a == "--no-prior") no_prior = true;
    else if (a == "--tilted") tilted = true;
    else if (a == "--no-range-bias") no_bias = true;
    else if (a == "--no-calibration") no_calibration = true;
    else { std::fprintf(stderr, "unknown option %s (see the header of bench_trials.cpp)\n", a.c_str()); return 2; }
  }
  std::vector<MapCase> map_cases;
  std::vector<double> errors;
  for (const auto& m : maps) {
    if (m == "raw") map_cases.push_back({m, 0, false});
    else if (m.rfind("mesh", 0) == 0) {
      map_cases.push_back({m, std::stod(m.substr(4)) / 100.0, true});
      errors.push_back(map_cases.back().mesh_error);
    } else { std::fprintf(stderr, "unknown map %s\n", m.c_str()); return 2; }
  }
  std::printf("robot    map    var   seed   right wrong refused  cover  median_ms  worst_mm worst_deg | vs map: right "
              "worst_mm worst_deg | pcl_right  pcl_ms\n");
  Tally total;
  for (const auto& rc : robot_cases()) {
    if (std::find(robots.begin(), robots.end(), rc.name) == robots.end()) continue;
    const auto robot = cellmap::robot::pose_robot(
        cellmap::robot::load_urdf(rc.urdf, cellmap::robot::Geometry::Collision, rt::example_packages()), rc.joints);
    const auto model = cellmap::robot::sample_robot(*robot, 20000, 1);
    const rb::SimMaps sm = rb::simulate_maps(*robot, errors, fields, frames, 1, 2, !no_bias, !no_calibration);
    {
      const auto& c = sm.raw_calibration;
      std::printf("# %s: range bias from the floor: %.2f +- %.2f mm at the image centre, weakest %s (%zu pixels, %zu "
                  "frames, residual %.1f mm)\n", rc.name.c_str(), c.field.at(0, 0) * 1000,
                  c.field.sigma_at(0, 0) * 1000, c.field.weakest.c_str(), c.pixels, c.frames, c.rms * 1000);
      double et, er;
      double ut, ur;
      rt::pose_error(sm.raw_shown.upright.inverse(), sm.base_in_map, ut, ur);
      rt::pose_error(sm.raw_shown.full.inverse(), sm.base_in_map, et, er);
      std::printf("# %s: raw depth shows the base %.1f mm %.2f deg off the truth (upright %.1f mm %.2f deg)\n",
                  rc.name.c_str(), et * 1000, er, ut * 1000, ur);
      for (const auto& [e, qs] : sm.quality)
        for (std::size_t f = 0; f < qs.size(); ++f) {
          rt::pose_error(sm.mesh_shown.at(e)[f].full.inverse(), sm.base_in_map, et, er);
          rt::pose_error(sm.mesh_shown.at(e)[f].upright.inverse(), sm.base_in_map, ut, ur);
          std::printf("# %s: mesh %.0f cm field %zu: field RMS %.1f mm (normal %.1f), map to truth median %.1f mm "
                      "(RMS %.1f, within 1 m of the base %.1f); shows the base %.1f mm %.2f deg off (upright %.1f mm %.2f deg)\n",
                      rc.name.c_str(), e * 100, f, qs[f].vector_rms * 1000, qs[f].normal_rms * 1000,
                      qs[f].c2c_median * 1000, qs[f].c2c_rms * 1000, qs[f].c2c_median_robot * 1000, et * 1000, er, ut * 1000,
                      ur);
        }
    }
    double reach = 0;
    for (const auto& p : model->points) reach = std::max(reach, static_cast<double>(p.norm()));
    for (const auto& mc : map_cases) {
      double bt, br;
      bounds(mc, bt, br);
      auto opt = options_for(mc, threads);
      opt.support = !no_support;
      opt.support_prior = !no_prior;
      opt.level = !tilted;
      for (int level : levels)
      for (const auto& variant : variants) {
        auto vopt = opt;
        if (variant == "no-inset") vopt.surface_inset = false;
        else if (variant != "base") { std::fprintf(stderr, "unknown variant %s\n", variant.c_str()); return 2; }
        Tally t;
        std::mt19937_64 rng(1000 + level);
        for (int k = 0; k < seeds; ++k) {
          // Trial k on mesh maps uses error field k mod fields.
          const PointCloud& map = !mc.mesh ? sm.raw_depth : sm.meshes.at(mc.mesh_error)[k % fields];
          const rb::Shown& shown = !mc.mesh ? sm.raw_shown : sm.mesh_shown.at(mc.mesh_error)[k % fields];
          const Eigen::Isometry3d seed = rt::offset_seed(sm.base_in_map, rng, level / 100.0, level * M_PI / 180);
          const auto t0 = std::chrono::steady_clock::now();
          const auto r = cellmap::robot::register_robot(map, *model, seed, vopt);
          t.seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
          double et, er;
          rt::pose_error(r.base_from_map, sm.base_in_map, et, er);
          const double st = std::sqrt(r.covariance.bottomRightCorner<3, 3>().trace());
          const double sr = std::sqrt(r.covariance.topLeftCorner<3, 3>().trace()) * 180 / M_PI;
          double mt, mr, ft, fr;
          rt::pose_error(r.base_from_map, shown.upright, mt, mr);
          rt::pose_error(r.base_from_map, shown.full, ft, fr);
          if (!r.ok || r.doubtful) ++t.refused;  // on_doubt: fail, the default
          else {
            t.map_right += mt <= bt && mr <= br;
            t.worst_map_t = std::max(t.worst_map_t, mt);
            t.worst_map_r = std::max(t.worst_map_r, mr);
            (et <= bt && er <= br ? t.right : t.wrong)++;
            t.covered += et <= 3 * st && er <= 3 * sr;
            t.worst_t = std::max(t.worst_t, et);
            t.worst_r = std::max(t.worst_r, er);
          }
          // The error split as the support plane and the fit share it: vertical / horizontal, tilt / yaw.
          const Eigen::Isometry3d d = r.base_from_map * sm.base_in_map;
          const Eigen::Vector3d zt = d.linear().col(2), xt = d.linear().col(0);
          const double tilt = std::acos(std::min(1.0, zt.z())) * 180 / M_PI, dyaw = std::atan2(xt.y(), xt.x()) * 180 / M_PI;
          if (verbose)
            std::printf("  dz %.1f dxy %.1f mm tilt %.2f yaw %.2f deg | ms %.0f %.0f %.0f %.0f |",
                        d.translation().z() * 1000, d.translation().head<2>().norm() * 1000, tilt, dyaw,
                        1000 * r.seconds_prepare, 1000 * r.seconds_search, 1000 * r.seconds_icp,
                        1000 * r.seconds_refine);
          if (verbose)
            std::printf("  %s %s %s %d #%d: %s err %.1f mm %.2f deg (vs map upright %.1f mm %.2f deg, full %.1f mm %.2f deg, plane dz %.1f mm, inset %.1f mm) sigma %.1f mm %.2f deg fit %.3f rmse %.4f margin %.3f "
                        "(rival %.3f at %.0f mm %.1f deg) %s\n",
                        rc.name.c_str(), mc.name.c_str(), variant.c_str(), level, k,
                        !r.ok ? "REF" : r.doubtful ? "DBT" : "ok ", et * 1000, er, mt * 1000, mr, ft * 1000, fr,
                        (r.support_offset - kStandTop) * 1000, r.inset * 1000, st * 1000,
                        sr, r.fitness, r.rmse, r.margin, r.rival_score, r.rival_distance * 1000,
                        r.rival_angle * 180 / M_PI, r.failure.c_str());
          if (k < pcl_seeds) {
            std::vector<Eigen::Vector3f> crop;
            const Eigen::Vector3f c = seed.translation().cast<float>();
            for (const auto& p : map.points)
              if ((p - c).norm() <= reach + 0.4) crop.push_back(p);
            const auto p0 = std::chrono::steady_clock::now();
            const auto T = pcl_icp(crop, *model, seed);
            t.pcl_seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count());
            rt::pose_error(T, sm.base_in_map, et, er);
            t.pcl_right += et <= bt && er <= br;
            ++t.pcl_runs;
          }
        }
        const int acc = t.right + t.wrong;
        std::printf("%-8s %-6s %-5s %2d/%2d  %5d %5d %7d  %5s  %9.0f  %8.1f %9.2f |        %5d %8.1f %9.2f | %4d/%-4d %7.0f\n",
                    rc.name.c_str(), mc.name.c_str(), variant.c_str(), level, level, t.right, t.wrong, t.refused,
                    acc ? std::to_string(100 * t.covered / acc).append("%").c_str() : "-",
                    1000 * median(t.seconds), 1000 * t.worst_t, t.worst_r, t.map_right, 1000 * t.worst_map_t,
                    t.worst_map_r, t.pcl_right, t.pcl_runs,
                    1000 * median(t.pcl_seconds));
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
