#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cstdlib>

#include "register_node.hpp"
#include "registration.hpp"
#include "cellmap/testing.hpp"
#include "sampling.hpp"
#include "trials.hpp"
#include "verdict.hpp"

namespace cellmap::robot::test {
namespace {
using cellmap::testing::make_node;
using cellmap::testing::TestContext;

struct Fixture {
  std::shared_ptr<RobotModel> robot;
  std::shared_ptr<PointCloud> model_cloud;
  Cell cell;
};

Fixture make_fixture(const Scenario& s) {
  Fixture f;
  f.robot = pose_robot(load_urdf(s.urdf, Geometry::Collision, example_packages()), s.joints);
  f.model_cloud = sample_robot(*f.robot, 20000, 1);
  CellOptions co;
  co.base_in_map = s.base_in_map;
  f.cell = make_cell(*f.robot, co);
  return f;
}

RegistrationOptions test_options() {
  RegistrationOptions o;
  o.threads = 2;
  return o;
}

TEST(Register, ReachesTruePoseFromPerturbedSeeds) {
  // 20 seeds per robot, 40 in all; ROBOT_TRIALS changes it for a longer measurement.
  const int per_cell = std::getenv("ROBOT_TRIALS") ? std::atoi(std::getenv("ROBOT_TRIALS")) : 20;
  int total = 0, good = 0;
  for (const auto& s : scenarios()) {
    const Fixture f = make_fixture(s);
    std::size_t robot_pts = 0;
    for (char c : f.cell.is_robot) robot_pts += c;
    std::mt19937_64 rng(99);
    int cell_good = 0;
    double worst_t = 0, worst_r = 0;
    for (int k = 0; k < per_cell; ++k) {
      const auto seed = perturbed_seed(s.base_in_map, rng, 0.30, 30 * M_PI / 180);
      const auto r = register_robot(f.cell.map, *f.model_cloud, seed, test_options());
      double et, er;
      pose_error(r.base_from_map, s.base_in_map, et, er);
      const bool hit = r.ok && et < 0.01 && er < 0.5;
      cell_good += hit;
      if (r.ok) { worst_t = std::max(worst_t, et); worst_r = std::max(worst_r, er); }
      if (!hit)
        std::printf("  %s trial %d: ok=%d err %.4f m %.3f deg fitness %.3f rmse %.4f restart %.0f deg %s\n",
                    s.name.c_str(), k, r.ok, et, er, r.fitness, r.rmse, r.restart_yaw * 180 / M_PI, r.failure.c_str());
    }
    std::printf("%s: map %zu points (%zu robot), %d/%d within 1 cm and 0.5 deg; worst accepted %.4f m %.3f deg\n",
                s.name.c_str(), f.cell.map.size(), robot_pts, cell_good, per_cell, worst_t, worst_r);
    total += per_cell;
    good += cell_good;
  }
  std::printf("all: %d/%d (%.1f%%)\n", good, total, 100.0 * good / total);
  EXPECT_GE(good, static_cast<int>(std::ceil(0.95 * total)));
}

TEST(Register, YawRestartsWidenTheBasinWithoutSearch) {
  const Fixture f = make_fixture(scenarios()[0]);
  int plain = 0, restarted = 0;
  const int n = 6;
  for (int k = 0; k < n; ++k) {
    // Seeds turned 40° either way and moved 15 cm: beyond plain ICP's reach here.
    const double yaw = (k % 2 ? 1 : -1) * 40 * M_PI / 180;
    Eigen::Isometry3d seed = f.cell.base_in_map;
    seed.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * seed.linear();
    seed.translation() += 0.15 * Eigen::Vector3d(std::cos(k), std::sin(k), 0);
    RegistrationOptions o = test_options();
    o.search = false;
    auto ok = [&](const RegistrationResult& r) {
      double et, er;
      pose_error(r.base_from_map, f.cell.base_in_map, et, er);
      return r.ok && et < 0.01 && er < 0.5;
    };
    plain += ok(register_robot(f.cell.map, *f.model_cloud, seed, o));
    o.yaw_restarts = {-30 * M_PI / 180, 30 * M_PI / 180};
    restarted += ok(register_robot(f.cell.map, *f.model_cloud, seed, o));
  }
  std::printf("search off, seeds 40 deg, 15 cm off: %d/%d plain, %d/%d with yaw restarts of +-30 deg\n", plain, n,
              restarted, n);
  EXPECT_GE(restarted, n - 1);
  EXPECT_GT(restarted, plain);
}

TEST(Register, CovarianceIsSmallAndPositive) {
  const Fixture f = make_fixture(scenarios()[0]);
  std::mt19937_64 rng(3);
  const auto r = register_robot(f.cell.map, *f.model_cloud, perturbed_seed(f.cell.base_in_map, rng, 0.2, 0.3),
                                test_options());
  ASSERT_TRUE(r.ok) << r.failure;
  ASSERT_TRUE(r.covariance_ok);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> es(r.covariance);
  EXPECT_GT(es.eigenvalues().minCoeff(), 0.0);
  // Calibrated, not optimistic: residuals within a 5 cm cell count once and the map's own 5 mm error is added,
  // so 2 mm noise gives a few mm, and the true error lies inside 3 sigma.
  const double st = std::sqrt(r.covariance.bottomRightCorner<3, 3>().trace());
  const double sr = std::sqrt(r.covariance.topLeftCorner<3, 3>().trace()) * 180 / M_PI;
  EXPECT_LT(st, 0.008);
  EXPECT_LT(sr, 0.5);
  double et, er;
  pose_error(r.base_from_map, f.cell.base_in_map, et, er);
  EXPECT_LT(et, 3 * st);
  EXPECT_LT(er, 3 * sr);
  // The robot stands on the table: the support was found and nothing else fits as well.
  EXPECT_TRUE(r.support);
  EXPECT_FALSE(r.doubtful) << r.doubt;
  EXPECT_GT(r.fitness, 0.2);
  EXPECT_LT(r.rmse, 0.004);
}

// A depth sensor's range bias pushes every surface away from it: the table top down, the robot's faces in. The
// support plane alone then sets the base as low as the table came out; the surface inset, seen on the robot's
// faces, lifts it back.
TEST(Register, SurfaceInsetUndoesARangeBias) {
  // Walked around: three headset positions, each one's points 6 mm too far along its rays (one view alone is a
  // shift, which the translation takes).
  Fixture f = make_fixture(scenarios()[0]);
  f.cell.map.points.clear();
  const Eigen::Vector3d c = f.cell.base_in_map.translation();
  for (double a : {-0.6, 1.5, 3.6}) {
    CellOptions co;
    co.base_in_map = f.cell.base_in_map;
    co.occluder = false;
    co.eye = c + Eigen::Vector3d(2.0 * std::cos(a), 2.0 * std::sin(a), 1.3);
    co.seed = static_cast<std::uint64_t>(10 + a * 10);
    const Cell view = make_cell(*f.robot, co);
    for (const auto& p : view.map.points)
      f.cell.map.points.push_back(p + 0.006f * (p - co.eye.cast<float>()).normalized());
  }
  auto height_error = [&](bool inset, double& metres) {
    RegistrationOptions o = test_options();
    o.surface_inset = inset;
    const auto r = register_robot(f.cell.map, *f.model_cloud, f.cell.base_in_map, o);
    ASSERT_TRUE(r.ok) << r.failure;
    metres = std::abs(((r.base_from_map * f.cell.base_in_map).translation()).z());
    if (inset) EXPECT_GT(r.inset, 0.001);
  };
  double with = 0, without = 0;
  height_error(false, without);
  height_error(true, with);
  // Measured: 2.5 mm low without, 1.7 mm with (inset 1.5 mm); the plane came out ~3 mm low.
  EXPECT_GT(without, 0.002);
  EXPECT_LT(with, without - 0.0006);
}

TEST(Register, MapWithoutTheRobotFailsClearly) {
  Fixture f = make_fixture(scenarios()[0]);
  PointCloud empty_cell;
  for (std::size_t i = 0; i < f.cell.map.size(); ++i)
    if (!f.cell.is_robot[i]) empty_cell.points.push_back(f.cell.map.points[i]);
  const auto r = register_robot(empty_cell, *f.model_cloud, f.cell.base_in_map, test_options());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.failure.find("poor fit"), std::string::npos) << r.failure;
}

TEST(Register, NodePublishesMapToBaseAndFailsOnPoorFit) {
  const auto s = scenarios()[1];
  Fixture f = make_fixture(s);
  auto map = std::make_shared<PointCloud>(f.cell.map);
  auto seed = std::make_shared<RigidTransform>();
  std::mt19937_64 rng(11);
  seed->transform = perturbed_seed(s.base_in_map, rng, 0.25, 0.4);
  seed->source_frame = "panda_link0";
  seed->target_frame = "map";
  {
    const auto node = make_node<RegisterNode>();
    TestContext ctx;
    ctx.set(RegisterNode::kMap, map);
    ctx.set(RegisterNode::kRobot, f.model_cloud);
    ctx.set(RegisterNode::kSeed, seed);
    node->run(ctx);
    auto t = ctx.out(RegisterNode::kTransform);
    ASSERT_TRUE(t);
    EXPECT_EQ(t->source_frame, "map");
    EXPECT_EQ(t->target_frame, f.model_cloud->frame);
    double et, er;
    pose_error(t->transform, s.base_in_map, et, er);
    EXPECT_LT(et, 0.01);
    EXPECT_LT(er, 0.5);
    // p_base = transform * p_map: the true base origin in the map lands on the base frame's origin.
    EXPECT_LT((t->transform * s.base_in_map.translation()).norm(), 0.01);
    EXPECT_EQ(std::get<std::vector<double>>(ctx.metrics.at("covariance")).size(), 36u);
    EXPECT_GT(ctx.real_metric("fitness"), 0.2);
  }
  {
    // An RMSE bound tighter than the 2 mm noise allows cannot be met: a clear error, no output.
    const auto node = make_node<RegisterNode>(std::map<std::string, ParamValue>{{"max_rmse", 0.0005}});
    TestContext ctx;
    ctx.set(RegisterNode::kMap, map);
    ctx.set(RegisterNode::kRobot, f.model_cloud);
    ctx.set(RegisterNode::kSeed, seed);
    try {
      node->run(ctx);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("robot.register: poor fit: rmse"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("above max_rmse 0.0005 m"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(ctx.out(RegisterNode::kTransform));
  }
}

// On a mesh map, a cell whose surface under the base is missing (the table top cut away around the robot) leaves
// nothing to hold the field off the height and tilt: the fit is doubtful and says why, where a depth map, whose
// fit needs no plane to be right, still only falls back to the whole crop. The node fails with the reason
// (on_doubt: fail) or reports it (warn).
TEST(Register, NoSupportOnAMeshMapIsADoubt) {
  const auto s = scenarios()[0];
  Fixture f = make_fixture(s);
  PointCloud cut;
  const Eigen::Vector3d foot = s.base_in_map.translation();
  for (std::size_t i = 0; i < f.cell.map.size(); ++i) {
    const Eigen::Vector3d p = f.cell.map.points[i].cast<double>();
    if (!f.cell.is_robot[i] && (p - foot).head<2>().norm() < 0.7 && std::abs(p.z() - foot.z()) < 0.08) continue;
    cut.points.push_back(f.cell.map.points[i]);
  }
  RegistrationOptions depth = test_options();
  const auto d = register_robot(cut, *f.model_cloud, s.base_in_map, depth);
  EXPECT_FALSE(d.support);
  EXPECT_FALSE(d.doubtful) << d.doubt;
  RegistrationOptions mesh = test_options();
  apply_mesh_preset(mesh, 0.02);
  const auto m = register_robot(cut, *f.model_cloud, s.base_in_map, mesh);
  EXPECT_FALSE(m.support);
  EXPECT_TRUE(m.doubtful);
  EXPECT_NE(m.doubt.find("doubtful fit: no surface the robot stands on was found under its base"), std::string::npos)
      << m.doubt;
  // With the plane there, the same mesh preset is not in doubt.
  const auto whole = register_robot(f.cell.map, *f.model_cloud, s.base_in_map, mesh);
  EXPECT_TRUE(whole.support);
  EXPECT_FALSE(whole.doubtful) << whole.doubt;

  auto seed = std::make_shared<RigidTransform>();
  seed->transform = s.base_in_map;
  seed->source_frame = f.model_cloud->frame;
  for (const char* on_doubt : {"fail", "warn"}) {
    const auto node = make_node<RegisterNode>("map: mesh\non_doubt: " + std::string(on_doubt));
    TestContext ctx;
    ctx.set(RegisterNode::kMap, std::make_shared<PointCloud>(cut));
    ctx.set(RegisterNode::kRobot, f.model_cloud);
    ctx.set(RegisterNode::kModel, f.robot);
    ctx.set(RegisterNode::kSeed, seed);
    if (std::string(on_doubt) == "fail") {
      try {
        node->run(ctx);
        ADD_FAILURE() << "no error";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("robot.register: doubtful fit: no surface the robot stands on"),
                  std::string::npos) << e.what();
      }
      EXPECT_FALSE(ctx.out(RegisterNode::kTransform));
    } else {
      node->run(ctx);
      EXPECT_TRUE(ctx.out(RegisterNode::kTransform));
      EXPECT_EQ(ctx.int_metric("doubtful"), 1);
      EXPECT_NE(std::get<std::string>(ctx.metrics.at("doubt")).find("no surface the robot stands on"),
                std::string::npos);
    }
  }
}

// A robot round about its own axis, a column on a drum with only a stub off it, is found where it stands, but
// little in its shape holds its turn about that axis: the fit says so by its own covariance, and is doubted (here
// beside a rival a few degrees round). The same column with an arm reaching out from it is not.
TEST(Register, ARobotRoundAboutItsAxisIsADoubtForItsTurn) {
  const auto shape = [](LinkShape::Kind kind, Eigen::Vector3d size, Eigen::Vector3d at) {
    LinkShape s;
    s.kind = kind;
    s.size = size;
    s.origin.translation() = at;
    return s;
  };
  RobotModel round;
  round.name = "round";
  round.base_frame = "base";
  RobotLink base{"base", Eigen::Isometry3d::Identity(), {}};
  base.on_base = true;
  base.shapes.push_back(shape(LinkShape::Kind::Cylinder, {0.12, 0.2, 0}, {0, 0, 0.1}));
  base.shapes.push_back(shape(LinkShape::Kind::Cylinder, {0.06, 0.7, 0}, {0, 0, 0.55}));
  base.shapes.push_back(shape(LinkShape::Kind::Box, {0.03, 0.03, 0.03}, {0.075, 0, 0.6}));
  round.links = {base};
  RobotModel reaching = round;
  reaching.links[0].shapes.push_back(shape(LinkShape::Kind::Box, {0.4, 0.08, 0.08}, {0.26, 0, 0.8}));
  const Eigen::Isometry3d at = scenarios()[0].base_in_map;
  CellOptions co;
  co.base_in_map = at;
  co.occluder = false;
  for (const RobotModel* robot : {&round, &reaching}) {
    const auto cloud = sample_robot(*robot, 20000, 1);
    const Cell cell = make_cell(*robot, co);
    const auto r = register_robot(cell.map, *cloud, at, test_options());
    ASSERT_TRUE(r.ok) << r.failure;
    double et, er;
    pose_error(r.base_from_map, at, et, er);
    EXPECT_LT(et, 0.005);
    if (robot == &round) {
      EXPECT_GT(r.fit_turn_sigma * 180 / M_PI, 0.4);
      EXPECT_GT(std::abs(r.fit_turn_axis.z()), 0.95);
      EXPECT_TRUE(r.doubtful);
      EXPECT_NE(r.doubt.find("the robot's shape pins its turn about its base's z only to"),
                std::string::npos) << r.doubt;
    } else {
      EXPECT_LT(r.fit_turn_sigma * 180 / M_PI, 0.2);
      EXPECT_LT(er, 0.3);
      EXPECT_FALSE(r.doubtful) << r.doubt;
    }
  }
  // Through the node on a mesh map: its preset's bound (2 deg) stands unless the graph sets one, and then that does.
  RobotModel stub = round;
  stub.links[0].shapes[2] = shape(LinkShape::Kind::Box, {0.1, 0.06, 0.06}, {0.11, 0, 0.6});
  for (const RobotModel* robot : {&stub, &reaching}) {
    const auto cloud = sample_robot(*robot, 20000, 1);
    const Cell cell = make_cell(*robot, co);
    auto seed = std::make_shared<RigidTransform>();
    seed->transform = at;
    seed->source_frame = cloud->frame;
    for (const std::string bound : {"", "0.4", "0.1"}) {
      const auto node = make_node<RegisterNode>("map: mesh\non_doubt: warn" +
                                                (bound.empty() ? "" : "\nmax_fit_turn_sigma: " + bound));
      TestContext ctx;
      ctx.set(RegisterNode::kMap, std::make_shared<PointCloud>(cell.map));
      ctx.set(RegisterNode::kRobot, cloud);
      ctx.set(RegisterNode::kSeed, seed);
      node->run(ctx);
      const double sigma = ctx.real_metric("fit_turn_sigma_deg");
      // Each case between the bounds it tells apart (measured 1.13 and 0.22 deg).
      if (robot == &stub) EXPECT_TRUE(sigma > 0.5 && sigma < 1.8) << sigma;
      else EXPECT_TRUE(sigma > 0.12 && sigma < 0.35) << sigma;
      const auto doubt = ctx.metrics.count("doubt") ? std::get<std::string>(ctx.metrics.at("doubt")) : std::string();
      EXPECT_EQ(doubt.find("pins its turn") != std::string::npos, sigma > (bound.empty() ? 2.0 : std::stod(bound)))
          << bound << ": " << doubt;
    }
  }
}

// The verdict on the fit's own turn alone: a fit with no rival near it is doubted when its widest turn is wider
// than max_fit_turn_sigma, and the clause names the axis (the corpus's Jaco, folded over its base: 0.48-0.74 deg
// about z, its fits 0.27-0.62 deg off; every other robot's at most 0.31 deg).
TEST(Register, AFitWhoseOwnTurnIsWideIsADoubt) {
  RegistrationResult r;
  r.fitness = 0.8;
  r.rmse = 0.003;
  r.covariance_ok = true;
  r.score = 0.8;
  r.margin = 0.3;
  r.support = true;
  r.fit_turn_sigma = 0.74 * M_PI / 180;
  const RegistrationOptions o = test_options();
  judge_fit(r, o, Eigen::Vector3d::Zero());
  EXPECT_TRUE(r.ok);
  EXPECT_TRUE(r.doubtful);
  EXPECT_EQ(r.doubt.rfind("doubtful fit: the robot's shape pins its turn about its base's z only to 0.74 deg, 1 sigma "
                          "of the fit alone, above max_fit_turn_sigma 0.40 deg: ", 0), 0u) << r.doubt;
  r.doubtful = false;
  r.fit_turn_axis = Eigen::Vector3d(0.6, 0.8, 0);
  judge_fit(r, o, Eigen::Vector3d::Zero());
  EXPECT_NE(r.doubt.find("about (0.60, 0.80, 0.00) in its base frame"), std::string::npos) << r.doubt;
  r.doubtful = false;
  r.doubt.clear();
  r.fit_turn_sigma = 0.31 * M_PI / 180;
  judge_fit(r, o, Eigen::Vector3d::Zero());
  EXPECT_FALSE(r.doubtful) << r.doubt;
  RegistrationOptions mesh = o;
  apply_mesh_preset(mesh, 0.02);
  r.fit_turn_sigma = 1.8 * M_PI / 180;
  judge_fit(r, mesh, Eigen::Vector3d::Zero());
  EXPECT_FALSE(r.doubtful) << r.doubt;
}

// The same cell turned as a whole, so the floor is a ceiling the robot hangs from, a wall it is mounted on, or a
// 30-degree slope: the support is looked for along the mount's axis, not the map's z, and the fit is as good as on
// the floor.
TEST(Register, ARobotHangingOnAWallOrOnASlopeIsFoundOnItsMount) {
  const auto s = scenarios()[0];
  const Fixture f = make_fixture(s);
  const std::pair<const char*, Eigen::Isometry3d> mounts[] = {
      {"floor", Eigen::Isometry3d::Identity()},
      {"ceiling", Eigen::Isometry3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))},
      {"wall", Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))},
      {"slope", Eigen::Isometry3d(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()))}};
  // Without the support (support: false) the search and the upright ICP still turn about the mount's axis.
  for (const bool support : {true, false})
    for (const auto& [name, turn] : mounts) {
      PointCloud map = f.cell.map;
      for (auto& p : map.points) p = (turn.cast<float>() * p).eval();
      const Eigen::Isometry3d truth = turn * s.base_in_map;
      RegistrationOptions opt = test_options();
      opt.support = support;
      std::mt19937_64 rng(7);
      int good = 0;
      double worst_t = 0, worst_r = 0;
      for (int k = 0; k < 6; ++k) {
        const Eigen::Isometry3d seed = turn * perturbed_seed(s.base_in_map, rng, 0.2, 20 * M_PI / 180);
        const auto r = register_robot(map, *f.model_cloud, seed, opt);
        double et, er;
        pose_error(r.base_from_map, truth, et, er);
        EXPECT_EQ(r.support, support) << name << " trial " << k;
        good += r.ok && et < 0.01 && er < 0.5;
        worst_t = std::max(worst_t, et);
        worst_r = std::max(worst_r, er);
      }
      std::printf("%s, support %d: %d/6 within 1 cm and 0.5 deg; worst %.4f m %.3f deg\n", name, support, good,
                  worst_t, worst_r);
      EXPECT_EQ(good, 6) << name << ", support " << support;
    }
}

// A robot on something its URDF does not hold (a 4 cm riser, or wheels under a chassis) floats above the surface
// found under its foot. The support prior would pull it into that surface (sim's corpus cells: 8-24 mm low, and
// accepted); the robot's own points put it higher, so the surface is left out. Each bound alone keeps it; on a mesh
// map the gap is as uncertain as the mesh's field, and 4 cm is within it.
TEST(Register, ARobotStandingOnWhatItsUrdfLacksIsNotPulledOntoTheSurfaceBelow) {
  const auto s = scenarios()[0];
  Fixture f = make_fixture(s);
  const Eigen::Vector3f lift(0, 0, 0.04f);
  PointCloud map = f.cell.map;
  for (std::size_t i = 0; i < map.size(); ++i)
    if (f.cell.is_robot[i]) map.points[i] += lift;
  Eigen::Isometry3d truth = s.base_in_map;
  truth.translation() += lift.cast<double>();
  std::mt19937_64 rng(3);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Isometry3d seed = perturbed_seed(truth, rng, 0.2, 20 * M_PI / 180);
    const auto r = register_robot(map, *f.model_cloud, seed, test_options());
    double et, er;
    pose_error(r.base_from_map, truth, et, er);
    EXPECT_TRUE(r.support_left_out) << "trial " << k << ": gap " << r.support_gap << " sigma " << r.support_gap_sigma;
    EXPECT_GT(r.support_gap, 0.005);
    EXPECT_GT(r.support_gap_sigma, 0);
    EXPECT_TRUE(r.ok && et < 0.005 && er < 0.3) << "trial " << k << ": " << et << " m " << er << " deg";
    EXPECT_FALSE(r.doubtful) << r.doubt;
    for (const bool by_sigmas : {false, true}) {
      RegistrationOptions loose = test_options();
      (by_sigmas ? loose.max_support_gap_sigmas : loose.max_support_gap) = by_sigmas ? 100 : 0.05;
      const auto kept = register_robot(map, *f.model_cloud, seed, loose);
      EXPECT_TRUE(kept.support && !kept.support_left_out) << "trial " << k << (by_sigmas ? " sigmas" : " metres");
    }
    RegistrationOptions mesh = test_options();
    apply_mesh_preset(mesh, 0.02);
    const auto m = register_robot(map, *f.model_cloud, seed, mesh);
    EXPECT_FALSE(m.support_left_out) << m.support_gap << " sigma " << m.support_gap_sigma;
    EXPECT_GE(m.support_gap_sigma, 0.02);
  }
  // Standing on the surface, the same fit keeps it, the gap measured.
  const auto on = register_robot(f.cell.map, *f.model_cloud, s.base_in_map, test_options());
  EXPECT_TRUE(on.support);
  EXPECT_FALSE(on.support_left_out) << on.support_gap << " sigma " << on.support_gap_sigma;
  EXPECT_GT(on.support_gap_sigma, 0);
  EXPECT_LT(std::abs(on.support_gap), 0.003);
}

// A seed tilted 12 degrees by hand (more than a support may be tilted) on a robot standing upright: the support is
// still looked for along gravity first, and found, and the fit is right.
TEST(Register, ASeedTiltedByHandStillFindsWhatTheRobotStandsOn) {
  const auto s = scenarios()[0];
  const Fixture f = make_fixture(s);
  for (int k = 0; k < 4; ++k) {
    const double dir = k * M_PI / 2;
    Eigen::Isometry3d seed = s.base_in_map;
    seed.linear() = Eigen::AngleAxisd(12 * M_PI / 180, Eigen::Vector3d(std::cos(dir), std::sin(dir), 0)) * seed.linear();
    const auto r = register_robot(f.cell.map, *f.model_cloud, seed, test_options());
    double et, er;
    pose_error(r.base_from_map, s.base_in_map, et, er);
    EXPECT_TRUE(r.support) << "tilted towards " << k * 90 << " deg";
    EXPECT_GT(r.support_normal.z(), std::cos(0.5 * M_PI / 180));
    EXPECT_TRUE(r.ok && et < 0.01 && er < 0.5) << et << " m " << er << " deg";
  }
}

// The seed names the robot's base frame: a seed of another robot's base is refused, not fitted.
TEST(Register, SeedOfAnotherBaseIsRefused) {
  const auto s = scenarios()[1];
  Fixture f = make_fixture(s);
  auto seed = std::make_shared<RigidTransform>();
  seed->transform = s.base_in_map;
  seed->source_frame = "base_link";
  const auto node = make_node<RegisterNode>();
  TestContext ctx;
  ctx.set(RegisterNode::kMap, std::make_shared<PointCloud>(f.cell.map));
  ctx.set(RegisterNode::kRobot, f.model_cloud);
  ctx.set(RegisterNode::kSeed, seed);
  try {
    node->run(ctx);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "robot.register: the seed is the pose of 'base_link', the robot cloud is in '" +
                                         f.model_cloud->frame + "': wire the same robot (robot.model) into robot.seed");
  }
}

}  // namespace
}  // namespace cellmap::robot::test
