#include <gtest/gtest.h>
#include <octomap/OcTree.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "cellmap/error.hpp"
#include "cellmap/kit/pose_yaml.hpp"
#include "cloud_distance.hpp"
#include "objects.hpp"
#include "referencing.hpp"
#include "voxel_eval.hpp"

using namespace cellmap;
using namespace cellmap::eval;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cellmap_test_eval_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::vector<Eigen::Vector3f> plane(int n, float step, float z) {
  std::vector<Eigen::Vector3f> p;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p.emplace_back(i * step, j * step, z);
  return p;
}

void write_ply(const fs::path& f, const std::vector<Eigen::Vector3f>& pts) {
  std::ofstream out(f);
  out << "ply\nformat ascii 1.0\nelement vertex " << pts.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  char buf[96];
  for (const auto& p : pts) {
    std::snprintf(buf, sizeof buf, "%.7g %.7g %.7g\n", p.x(), p.y(), p.z());
    out << buf;
  }
}

}  // namespace

TEST(CloudDistance, PlaneShiftedByOneCentimetre) {
  const auto ref = plane(100, 0.01f, 0.0f);
  const auto cmp = plane(100, 0.01f, 0.01f);
  const auto s = summarize(nearest_distances(cmp, ref, 2), 0.0, 4, 0.03);
  EXPECT_EQ(s.count, 10000u);
  EXPECT_NEAR(s.mean, 0.01, 1e-7);
  EXPECT_NEAR(s.rms, 0.01, 1e-7);
  EXPECT_NEAR(s.max, 0.01, 1e-7);
  for (double p : s.percentiles) EXPECT_NEAR(p, 0.01, 1e-7);
  // All in bin [0.0075, 0.015).
  EXPECT_EQ(s.histogram[1], 10000.0);
  EXPECT_NEAR(s.bin_width, 0.0075, 1e-12);
}

TEST(CloudDistance, OverlapLeavesFarPointsOut) {
  auto cmp = plane(50, 0.01f, 0.02f);
  const auto ref = plane(50, 0.01f, 0.0f);
  for (int i = 0; i < 100; ++i) cmp.emplace_back(5.0f + i * 0.01f, 0.0f, 0.0f);  // outside the reference
  const auto all = summarize(nearest_distances(cmp, ref, 2), 0.0, 10, 0.0);
  const auto overlap = summarize(nearest_distances(cmp, ref, 2), 0.1, 10, 0.0);
  EXPECT_EQ(overlap.count, 2500u);
  EXPECT_EQ(overlap.excluded, 100u);
  EXPECT_NEAR(overlap.mean, 0.02, 1e-7);
  EXPECT_NEAR(overlap.max, 0.02, 1e-7);
  EXPECT_GT(all.max, 4.0);
  EXPECT_THROW(summarize(nearest_distances(cmp, ref, 1), 0.001, 10, 0.0), Error);
}

TEST(CloudDistance, PercentilesInterpolateOrderStatistics) {
  std::vector<float> d;
  for (int i = 1; i <= 100; ++i) d.push_back(float(i));
  const auto s = summarize(d, 0.0, 4, 0.0);
  EXPECT_NEAR(s.percentiles[2], 50.5, 1e-9);  // p50
  EXPECT_NEAR(s.percentiles[0], 10.9, 1e-9);  // p10: 1 + 0.1 * 99
  EXPECT_NEAR(s.percentiles[6], 99.01, 1e-6); // p99
  EXPECT_NEAR(s.mean, 50.5, 1e-9);
  EXPECT_EQ(s.histogram[0] + s.histogram[1] + s.histogram[2] + s.histogram[3], 100.0);
}

TEST(CloudDistance, EqualsCloudComparesC2C) {
  if (!fs::exists("/usr/bin/CloudCompare")) GTEST_SKIP() << "/usr/bin/CloudCompare is not installed";
  // A noisy box corner scanned twice, the second shifted and sparser: distances of a few mm to a few cm.
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> g(0, 0.003f);
  auto scan = [&](int n, const Eigen::Vector3f& shift) {
    std::vector<Eigen::Vector3f> p;
    for (int i = 0; i < n; ++i) {
      const int face = i % 3;
      Eigen::Vector3f q(u(rng), u(rng), u(rng));
      q[face] = 0;
      p.push_back(q + shift + Eigen::Vector3f(g(rng), g(rng), g(rng)));
    }
    return p;
  };
  const auto cmp = scan(20000, {0.01f, -0.005f, 0.02f});
  const auto ref = scan(8000, {0, 0, 0});
  const fs::path dir = temp_dir("cc");
  write_ply(dir / "a.ply", cmp);
  write_ply(dir / "b.ply", ref);
  const std::string cmd = "cd '" + dir.string() +
                          "' && QT_QPA_PLATFORM=offscreen /usr/bin/CloudCompare -SILENT -AUTO_SAVE OFF -O a.ply -O b.ply "
                          "-C2C_DIST -C_EXPORT_FMT ASC -PREC 8 -SAVE_CLOUDS > cc.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  fs::path out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("a_C2C_DIST", 0) == 0) out = e.path();
  ASSERT_FALSE(out.empty()) << "CloudCompare wrote no a_C2C_DIST*.asc";
  // Our distances are computed from the coordinates as CloudCompare read them back (7 digits in the PLY).
  std::vector<Eigen::Vector3f> cmp_read, ref_read;
  auto read_ply = [](const fs::path& f) {
    std::ifstream in(f);
    std::string line;
    while (std::getline(in, line) && line != "end_header") {
    }
    std::vector<Eigen::Vector3f> p;
    float x, y, z;
    while (in >> x >> y >> z) p.emplace_back(x, y, z);
    return p;
  };
  cmp_read = read_ply(dir / "a.ply");
  ref_read = read_ply(dir / "b.ply");
  const auto ours = nearest_distances(cmp_read, ref_read, 2);
  std::ifstream in(out);
  std::vector<double> cc;
  double x, y, z, d;
  while (in >> x >> y >> z >> d) cc.push_back(d);
  ASSERT_EQ(cc.size(), ours.size());
  double worst = 0, sum_cc = 0, sum_ours = 0;
  for (std::size_t i = 0; i < cc.size(); ++i) {
    worst = std::max(worst, std::abs(cc[i] - ours[i]));
    sum_cc += cc[i];
    sum_ours += ours[i];
  }
  EXPECT_LT(worst, 1e-4);
  EXPECT_NEAR(sum_ours / ours.size(), sum_cc / cc.size(), 1e-6);
  EXPECT_GT(sum_cc / cc.size(), 0.005);  // the comparison is not trivially zero
  fs::remove_all(dir);
}

namespace {

// A 20 cm cube on the grid [0, 0.2)^3 at 5 cm: 4x4x4 = 64 voxels, the 8 inner ones hidden by the 56 outer ones.
std::vector<GtObject> cube_object() {
  GtSolid s;
  s.pose.translation() = Eigen::Vector3d(0.1, 0.1, 0.1);
  s.size = Eigen::Vector3d::Constant(0.2);
  return {GtObject{"cube", "box", {s}}};
}

void mark_shell(octomap::OcTree& t) {
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y)
      for (int z = 0; z < 4; ++z) {
        const bool shell = x == 0 || y == 0 || z == 0 || x == 3 || y == 3 || z == 3;
        if (shell) t.updateNode(octomap::point3d(0.025f + x * 0.05f, 0.025f + y * 0.05f, 0.025f + z * 0.05f), true);
      }
}

}  // namespace

TEST(Voxels, HandBuiltMapCountsAndHiddenFalseNegatives) {
  octomap::OcTree t(0.05);
  mark_shell(t);
  VoxelParams p;
  auto r = evaluate_voxels(t, cube_object(), p);
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(r.total.truth, 64u);
  EXPECT_EQ(r.total.fp, 0u);
  EXPECT_EQ(r.total.fn, 8u);
  EXPECT_EQ(r.total.fn_hidden, 8u);
  EXPECT_EQ(r.total.fn_unknown, 8u);

  // A hole in the shell is a reachable false negative; the inner voxel behind it stays hidden.
  t.setNodeValue(octomap::point3d(0.075f, 0.075f, 0.175f), -2.0f);
  // Two false positives: one touching the cube, one 5 cm off it; a third 1 m away belongs to nobody.
  t.updateNode(octomap::point3d(0.225f, 0.075f, 0.075f), true);
  t.updateNode(octomap::point3d(0.275f, 0.075f, 0.075f), true);
  t.updateNode(octomap::point3d(1.225f, 0.075f, 0.075f), true);
  r = evaluate_voxels(t, cube_object(), p);
  EXPECT_EQ(r.total.fn, 9u);
  EXPECT_EQ(r.total.fn_reachable, 1u);
  EXPECT_EQ(r.total.fn_hidden, 8u);
  EXPECT_EQ(r.total.fn_unknown, 8u);  // the hole is known free
  EXPECT_EQ(r.total.fp, 2u);
  EXPECT_EQ(r.fp_elsewhere, 0u);      // 1 m away is outside the evaluated region
}

TEST(Voxels, PartialOverlapAndNamedSelection) {
  // The cube shifted by 1 cm touches a fifth voxel along x; with min_overlap 0.3 that sliver does not count.
  auto objs = cube_object();
  objs[0].solids[0].pose.translation().x() += 0.01;
  GtSolid table;
  table.pose.translation() = Eigen::Vector3d(0.5, 0.5, -0.1);
  table.size = Eigen::Vector3d(2, 2, 0.2);
  objs.push_back(GtObject{"table", "table", {table}});
  octomap::OcTree t(0.05);
  VoxelParams p;
  p.evaluate = {"cube"};
  auto r = evaluate_voxels(t, objs, p);
  ASSERT_EQ(r.objects.size(), 1u);
  EXPECT_EQ(r.total.truth, 80u);
  // The cube stands on the table: its bottom layer can only be reached from the side.
  EXPECT_EQ(r.total.fn, 80u);
  p.min_overlap = 0.3;
  r = evaluate_voxels(t, objs, p);
  EXPECT_EQ(r.total.truth, 64u);
  p.evaluate = {"chair"};
  EXPECT_THROW(evaluate_voxels(t, objs, p), Error);
}

TEST(Voxels, ReadsTheSimulatorsObjectsFile) {
  const fs::path dir = temp_dir("obj");
  std::ofstream(dir / "objects.yaml") << "frame: base_link\nobjects:\n  - name: cuboid\n    category: box\n    parts:\n"
                                         "      - {shape: box, center: [0.1, 0.1, 0.1], quaternion_xyzw: [0, 0, 0, 1], size: [0.2, 0.2, 0.2]}\n"
                                         "      - {shape: cylinder, center: [1, 0, 0], quaternion_xyzw: [0, 0, 0, 1], radius: 0.1, height: 0.5}\n";
  std::string frame;
  const auto objs = read_objects_yaml(dir / "objects.yaml", &frame);
  EXPECT_EQ(frame, "base_link");
  ASSERT_EQ(objs.size(), 1u);
  ASSERT_EQ(objs[0].solids.size(), 2u);
  EXPECT_TRUE(objs[0].solids[1].cylinder);
  EXPECT_TRUE(inside(objs[0].solids[1], Eigen::Vector3d(1.05, 0.05, 0.2)));
  std::ofstream(dir / "bad.yaml") << "objects:\n  - name: a\n    parts:\n      - {shape: cone, center: [0, 0, 0], quaternion_xyzw: [0, 0, 0, 1]}\n";
  try {
    read_objects_yaml(dir / "bad.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "bad.yaml").string() + ":4:17: objects[0].parts[0].shape: unknown shape 'cone' (expected box or cylinder)");
  }
  fs::remove_all(dir);
}

TEST(Referencing, MillimetresAndDegrees) {
  Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
  truth.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  truth.translation() = Eigen::Vector3d(1, -2, 0.5);
  Eigen::Isometry3d est = truth;
  est.translation() += Eigen::Vector3d(0.006, 0.008, 0);  // 10 mm
  est.linear() = est.linear() * Eigen::AngleAxisd(2.0 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto e = transform_error(est, truth);
  EXPECT_NEAR(e.translation_mm, 10.0, 1e-9);
  EXPECT_NEAR(e.rotation_deg, 2.0, 1e-9);
  EXPECT_NEAR(transform_error(truth, truth).rotation_deg, 0.0, 1e-6);

  const fs::path dir = temp_dir("pose");
  std::ofstream(dir / "pose.yaml") << "matrix:\n  - [1, 0, 0, 0.5]\n  - [0, 1, 0, 0]\n  - [0, 0, 1, 0]\n  - [0, 0, 0, 1]\n";
  EXPECT_NEAR(kit::read_pose_file(dir / "pose.yaml").translation().x(), 0.5, 1e-12);
  // The same forms robot.seed reads: 16 values are the same matrix as 4 rows.
  std::ofstream(dir / "flat.yaml") << "matrix: [1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n";
  EXPECT_TRUE(kit::read_pose_file(dir / "flat.yaml").isApprox(kit::read_pose_file(dir / "pose.yaml"), 0));
  std::ofstream(dir / "bad.yaml") << "matrix:\n  - [1, 0, 0]\n";
  const std::string bad = (dir / "bad.yaml").string();
  try {
    kit::read_pose_file(dir / "bad.yaml");
    ADD_FAILURE() << "a 1-row matrix was read";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), (bad + ":2:3: matrix: expected 4 rows or 16 values, got 1").c_str());
  }
  fs::remove_all(dir);
}
