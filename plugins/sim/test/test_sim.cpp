#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include <unistd.h>

#include <cstring>

#include "cell_description.hpp"
#include "cellmap/error.hpp"
#include "ground_truth.hpp"
#include "simulate.hpp"

using namespace cellmap;
using namespace cellmap::sim;
namespace fs = std::filesystem;

namespace {

const fs::path kCalibration = "tests/data/hololens2/longthrow-calibration/calibration/rm_depth_longthrow";

// The demo's cell, graphs/cells/demo_cell.yaml (CMakeLists passes its path): the one the pipelines map.
const fs::path kCell = CELLMAP_DEMO_CELL;

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<double> split_csv(const std::string& line) {
  std::vector<double> v;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(std::stod(item));
  return v;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("cellmap_test_sim_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double scene_distance(const Scene& sc, const Eigen::Vector3d& p_cell) {
  double best = 1e9;
  for (const auto& s : sc.solids) best = std::min(best, std::abs(signed_distance(s, p_cell)));
  return best;
}

SimParams quiet_params(int frames) {
  SimParams p;
  p.calibration = kCalibration;
  p.walk.frames = frames;
  p.noise.enabled = false;
  p.pose_noise = false;
  return p;
}

}  // namespace

TEST(CellDescription, ParsesObjectsAndPlacesThemOnTheTable) {
  const auto cell = load_cell(kCell);
  ASSERT_EQ(cell.objects.size(), 8u);  // floor, 2 walls, table, cuboid, can, bar, crate
  EXPECT_TRUE(cell.has_robot);
  const auto& cuboid = cell.objects[4];
  EXPECT_EQ(cuboid.name, "cuboid");
  const Aabb b = bounds(cuboid);
  EXPECT_NEAR(b.min.z(), 0.75, 1e-9);
  EXPECT_NEAR(b.max.z(), 1.05, 1e-9);
  EXPECT_EQ(cell.objects[3].parts.size(), 5u);  // top + 4 legs
}

TEST(CellDescription, ErrorsNameFileLineAndColumn) {
  const std::string bad = "floor: {size: [5, 5]}\nobjects:\n  - name: a\n    type: box\n    size: [0.2, 0.2]\n    position: [0, 0, 0]\n";
  try {
    parse_cell(bad, "cell.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "cell.yaml:5:11: objects[0].size: expected 3 numbers, got 2");
  }
  try {
    parse_cell("floor: {size: [5, 5]}\nobjects:\n  - {type: sphere, position: [0, 0, 0]}\n", "c.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "c.yaml:3:12: objects[0].type: unknown type 'sphere' (expected box, cylinder or bar)");
  }
  try {
    parse_cell("floor: {size: [5, 5], thikness: 0.1}\n", "c.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "c.yaml:1:23: floor: unknown key 'thikness' (expected one of: center, size, thickness)");
  }
  EXPECT_THROW(parse_cell("floor: {size: [5, 5]}\nobjects:\n  - {type: box, size: [1,1,1], position: [0,0,0], on: desk}\n", "c.yaml"), Error);
  EXPECT_THROW(parse_cell("floor: {size: [5, .nan]}\n", "c.yaml"), Error);
}

TEST(RayTable, RealCalibrationGivesUnitRays) {
  const auto t = load_ray_table(kCalibration);
  ASSERT_EQ(t.rays.size(), 320u * 288u);
  for (const auto& r : t.rays) ASSERT_NEAR(r.norm(), 1.0f, 1e-5f);
  // uv2xy row 0 col 0 is (-0.93996, -0.94466): the ray is normalize([x, y, 1]).
  const Eigen::Vector3f r0 = Eigen::Vector3f(-0.9399581f, -0.9446647f, 1.0f).normalized();
  EXPECT_NEAR((t.rays[0] - r0).norm(), 0.0f, 1e-5f);
  EXPECT_TRUE(t.rig_to_camera.linear().isUnitary(1e-6));
}

TEST(Render, NoiseFreeRangeMatchesThePlane) {
  // Only a floor; the camera 1.5 m above it looks straight down, tilted a little so the range varies.
  const auto cell = parse_cell("floor: {size: [20, 20]}\n", "f.yaml");
  const Scene sc = build_scene(cell, nullptr);
  const Bvh bvh(sc.mesh);
  const auto rays = load_ray_table(kCalibration);
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  cam.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX())).toRotationMatrix();
  cam.translation() = Eigen::Vector3d(0.1, 0.2, 1.5);
  NoiseParams off;
  off.enabled = false;
  const auto f = render_frame(bvh, rays, cam, off, 1, 0);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < rays.rays.size(); ++i) {
    const Eigen::Vector3d d = cam.linear() * rays.rays[i].cast<double>();
    if (d.z() >= -1e-3) continue;
    const double analytic = 1.5 / -d.z();
    if (analytic > off.max_range) {
      EXPECT_EQ(f.depth[i], 0);
      continue;
    }
    ASSERT_NEAR(f.depth[i] / 1000.0, analytic, 0.00051) << "pixel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 80000u);
}

TEST(Render, NoiseStatisticsMatchTheParameters) {
  // A wall 2 m in front of the camera.
  const auto cell = parse_cell("floor: {size: [4, 4]}\nwalls: {height: 6, sides: [x_max]}\n", "w.yaml");
  const Scene sc = build_scene(cell, nullptr);
  const Bvh bvh(sc.mesh);
  const auto rays = load_ray_table(kCalibration);
  Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // camera z along +x, x along -y, y down
  cam.linear() = R;
  cam.translation() = Eigen::Vector3d(0.0, 0.0, 3.0);
  NoiseParams np;
  np.flying_rate = 0;
  np.edge_flying = 0;
  np.dropout = 0;
  np.grazing_deg = 89.9;
  NoiseParams off = np;
  off.enabled = false;
  const auto clean = render_frame(bvh, rays, cam, off, 1, 0);
  std::vector<double> centre_err, corner_err;
  const int W = rays.width;
  for (int frame = 0; frame < 40; ++frame) {
    const auto f = render_frame(bvh, rays, cam, np, 7, frame);
    for (int v = 160; v < 180; ++v)
      for (int u = 150; u < 170; ++u) {
        const std::size_t i = std::size_t(v) * W + u;
        centre_err.push_back((f.depth[i] - clean.depth[i]) / 1000.0);
      }
    for (int v = 0; v < 6; ++v)
      for (int u = 0; u < 6; ++u) {
        const std::size_t i = std::size_t(v) * W + u;
        if (clean.depth[i] && f.depth[i]) corner_err.push_back((f.depth[i] - clean.depth[i]) / 1000.0);
      }
  }
  auto mean = [](const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / v.size(); };
  const double m = mean(centre_err);
  double var = 0;
  for (double e : centre_err) var += (e - m) * (e - m);
  const double sd = std::sqrt(var / (centre_err.size() - 1));
  // Centre: bias 5 mm plus a tiny quadratic part; std 2.5 mm widened a hair by mm rounding.
  EXPECT_NEAR(m, np.bias.center, 0.0004);
  EXPECT_NEAR(sd, std::sqrt(np.range_std * np.range_std + 1e-6 / 12), 0.0002);
  // The corner rays are the widest: bias_center + bias_edge * (angle / max_angle)^2, about 3.3 cm there.
  ASSERT_GT(corner_err.size(), 500u);
  EXPECT_GT(mean(corner_err), np.bias.center + 0.8 * np.bias.edge);
  EXPECT_LT(mean(corner_err), np.bias.center + np.bias.edge + 0.001);
}

TEST(Render, FlyingPixelsGrowBeyondTheCutOff) {
  const auto cell = parse_cell("floor: {size: [12, 4]}\nwalls: {height: 6, sides: [x_max]}\n", "w.yaml");
  const Scene sc = build_scene(cell, nullptr);
  const Bvh bvh(sc.mesh);
  const auto rays = load_ray_table(kCalibration);
  NoiseParams np;
  np.edge_flying = 0;
  np.bias.edge = 0;
  np.max_range = 6;
  auto fly_fraction = [&](double distance) {
    Eigen::Isometry3d cam = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    cam.linear() = R;
    cam.translation() = Eigen::Vector3d(6.0 - distance, 0.0, 3.0);
    const auto f = render_frame(bvh, rays, cam, np, 3, 0);
    NoiseParams off = np;
    off.enabled = false;
    const auto clean = render_frame(bvh, rays, cam, off, 3, 0);
    std::size_t n = 0, far = 0;
    for (int v = 134; v < 154; ++v)
      for (int u = 150; u < 170; ++u) {
        const auto i = std::size_t(v) * rays.width + u;
        if (!f.depth[i] || !clean.depth[i]) continue;
        ++n;
        far += std::abs((f.depth[i] - clean.depth[i]) / 1000.0 - np.bias.center) > 0.02;
      }
    return double(far) / n;
  };
  EXPECT_LT(fly_fraction(3.0), 0.01);
  const double at38 = fly_fraction(3.8);  // 0.5 * 0.5 = 25% fly, most by more than 2 cm
  EXPECT_GT(at38, 0.15);
  EXPECT_LT(at38, 0.3);
}

TEST(Simulate, RecordingHasTheStreamRecorderLayout) {
  auto p = quiet_params(4);
  const auto cell = load_cell(kCell);
  const auto r = simulate(cell, nullptr, p, 2);
  const fs::path dir = temp_dir("rec");
  write_recording(dir, r.rays, recording_frames(r), RecordingLayout::Both);

  const fs::path frames = dir / "Depth Long Throw";
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(frames)) names.insert(e.path().filename().string());
  ASSERT_EQ(names.size(), 8u);
  const std::string header = "P5\n320 288\n65535\n";
  for (std::size_t i = 0; i < r.ticks.size(); ++i) {
    const std::string ts = std::to_string(r.ticks[i]);
    ASSERT_TRUE(names.count(ts + ".pgm")) << ts;
    ASSERT_TRUE(names.count(ts + "_ab.pgm")) << ts;
    for (const auto* suffix : {".pgm", "_ab.pgm"}) {
      const auto data = read_all(frames / (ts + suffix));
      ASSERT_EQ(data.size(), header.size() + 320u * 288u * 2u);
      EXPECT_EQ(data.substr(0, header.size()), header);
    }
  }
  EXPECT_EQ(r.ticks[1] - r.ticks[0], 2000000);  // 5 Hz in 100 ns ticks
  EXPECT_EQ(fs::file_size(dir / "Depth Long Throw_lut.bin"), 320u * 288u * 3u * 4u);

  std::ifstream ext(dir / "Depth Long Throw_extrinsics.txt");
  std::string line;
  std::getline(ext, line);
  const auto e = split_csv(line);
  ASSERT_EQ(e.size(), 16u);
  EXPECT_EQ(e[12], 0.0);
  EXPECT_EQ(e[15], 1.0);

  std::ifstream poses(dir / "Depth Long Throw_rig2world.txt");
  std::vector<std::vector<double>> rows;
  while (std::getline(poses, line)) rows.push_back(split_csv(line));
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), 17u);
    EXPECT_EQ(static_cast<std::int64_t>(rows[i][0]), r.ticks[i]);
  }

  // The tar holds the same members, ab image first, as the device writes them.
  const std::string list_cmd = "tar -tf '" + (dir / "Depth Long Throw.tar").string() + "'";
  FILE* pipe = popen(list_cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<std::string> members;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) {
    std::string s(buf);
    s.erase(s.find_last_not_of('\n') + 1);
    members.push_back(s);
  }
  EXPECT_EQ(pclose(pipe), 0);
  ASSERT_EQ(members.size(), 8u);
  EXPECT_EQ(members[0], std::to_string(r.ticks[0]) + "_ab.pgm");
  EXPECT_EQ(members[1], std::to_string(r.ticks[0]) + ".pgm");

  // Unprojecting as StreamRecorderConverter does (points = depth * lut / 1000, cam2world = rig2world @ inv(rig2cam))
  // lands on the scene's surfaces.
  Eigen::Matrix4d rig2cam, rig2world;
  for (int k = 0; k < 16; ++k) rig2cam(k / 4, k % 4) = e[k];
  for (int k = 0; k < 16; ++k) rig2world(k / 4, k % 4) = rows[2][k + 1];
  const Eigen::Matrix4d cam2world = rig2world * rig2cam.inverse();
  const auto depth = read_all(frames / (std::to_string(r.ticks[2]) + ".pgm"));
  const auto lut = read_all(dir / "Depth Long Throw_lut.bin");
  const Eigen::Isometry3d cell_from_world = r.world_from_cell.inverse();
  std::size_t valid = 0;
  double worst = 0;
  for (std::size_t i = 0; i < 320u * 288u; i += 7) {
    const auto hi = static_cast<unsigned char>(depth[header.size() + 2 * i]), lo = static_cast<unsigned char>(depth[header.size() + 2 * i + 1]);
    const int mm = hi * 256 + lo;
    if (!mm) continue;
    float ray[3];
    std::memcpy(ray, &lut[i * 12], 12);
    const Eigen::Vector4d pc(ray[0] * mm / 1000.0, ray[1] * mm / 1000.0, ray[2] * mm / 1000.0, 1.0);
    const Eigen::Vector3d pw = (cam2world * pc).head<3>();
    worst = std::max(worst, scene_distance(r.scene, cell_from_world * pw));
    ++valid;
  }
  EXPECT_GT(valid, 5000u);
  EXPECT_LT(worst, 0.002);  // mm rounding, float32 files and 9 significant digits
  fs::remove_all(dir);
}

TEST(Simulate, GroundTruthLiesOnTheSurfacesAndContactFacesAreHidden) {
  auto p = quiet_params(2);
  p.gt_spacing = 0.02;
  const auto cell = load_cell(kCell);
  const auto r = simulate(cell, nullptr, p, 2);
  ASSERT_GT(r.ground_truth.size(), 50000u);
  const Eigen::Isometry3d cw = r.world_from_cell.inverse();
  const Aabb cuboid = bounds(r.scene.cell.objects[4]);
  std::size_t under_cuboid = 0;
  for (const auto& q : r.ground_truth.points) {
    const Eigen::Vector3d c = cw * q.cast<double>();
    ASSERT_LT(scene_distance(r.scene, c), 1e-5);
    // Nothing on the table top under the cuboid (its bottom face and the table under it touch).
    if (std::abs(c.z() - 0.75) < 1e-4) {
      const Eigen::Vector3d local = r.scene.cell.objects[4].parts[0].pose.inverse() * c;
      under_cuboid += std::abs(local.x()) < 0.09 && std::abs(local.y()) < 0.09;
    }
  }
  EXPECT_EQ(under_cuboid, 0u);
  (void)cuboid;
  // The world is y up: the floor (cell z = 0) is one horizontal plane at the first camera's height below.
  const Eigen::Vector3d up = r.world_from_cell.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(up.y(), 1.0, 1e-12);
}

TEST(Simulate, LocalisationErrorIsAsConfigured) {
  const Scene sc = build_scene(load_cell(kCell), nullptr);
  WalkParams w;
  w.frames = 400;
  const auto truth = walk(sc, w);
  PoseErrorParams e;
  e.drift_translation = 0;
  e.drift_rotation_deg = 0;
  const auto reported = perturb_poses(truth, e, 5);
  double sq = 0, angle = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    sq += (truth[i].translation() - reported[i].translation()).squaredNorm();
    angle += Eigen::AngleAxisd(truth[i].linear().transpose() * reported[i].linear()).angle();
  }
  const double rms_per_axis = std::sqrt(sq / (3.0 * truth.size()));
  EXPECT_NEAR(rms_per_axis, e.jitter_translation, 0.0002);
  // The mean angle of a rotation with per-axis std s is s * sqrt(8 / pi) (a Maxwell distribution).
  EXPECT_NEAR(angle / truth.size() * 180 / M_PI, e.jitter_rotation_deg * std::sqrt(8 / M_PI), 0.01);
  // Drift accumulates: with it, late frames are worse than early ones.
  PoseErrorParams d;
  d.jitter_translation = 0;
  d.jitter_rotation_deg = 0;
  const auto drifted = perturb_poses(truth, d, 5);
  EXPECT_LT((drifted[10].translation() - truth[10].translation()).norm(),
            (drifted[399].translation() - truth[399].translation()).norm());
}

TEST(Simulate, SpatialMeshIsCoarseAndAboutFiveCentimetresOff) {
  auto p = quiet_params(30);
  const auto r = simulate(load_cell(kCell), nullptr, p, 2);
  ASSERT_GT(r.spatial.group_names.size(), 3u);
  ASSERT_GT(r.spatial.triangles.size(), 500u);
  const Eigen::Isometry3d cw = r.world_from_cell.inverse();
  double sq = 0;
  for (const auto& v : r.spatial.vertices) {
    const double d = scene_distance(r.scene, cw * v.cast<double>());
    sq += d * d;
  }
  const double rms = std::sqrt(sq / r.spatial.vertices.size());
  // Only the displacement's normal part moves a vertex off the surface: about error / sqrt(3).
  EXPECT_GT(rms, 0.015);
  EXPECT_LT(rms, 0.06);
  const fs::path dir = temp_dir("obj");
  write_obj(r.spatial, dir / "mesh.obj", "test");
  std::ifstream in(dir / "mesh.obj");
  std::string line;
  std::size_t objects = 0, faces = 0;
  while (std::getline(in, line)) {
    objects += line.rfind("o ", 0) == 0;
    faces += line.rfind("f ", 0) == 0;
  }
  EXPECT_EQ(objects, r.spatial.group_names.size());
  EXPECT_EQ(faces, r.spatial.triangles.size());
  fs::remove_all(dir);
}

// The bias forms other than the radial one, on the pinhole table: each as its description says.
TEST(SensorBias, TableOneHoldsThePapersFivePointsAtOneAndTwoMetres) {
  const RayTable rays = pinhole_ray_table();
  BiasParams p;
  p.form = BiasForm::TableOne;
  const SensorBias b(rays, p, 1);
  // The points halfway from the centre to each edge (pixel centres half a pixel off them: within 1 mm of the steep
  // vertical gradient); Table I's mean reading less the distance.
  const auto at = [&](int col, int row, double range) { return b.at(std::size_t(row) * rays.width + col, range); };
  const int W = rays.width, H = rays.height;
  EXPECT_NEAR(at(W / 2, H / 2, 1.0), 0.05233, 0.001);
  EXPECT_NEAR(at(W / 2, H / 4, 1.0), 0.01907, 0.001);
  EXPECT_NEAR(at(W / 2, 3 * H / 4, 1.0), -0.11187, 0.001);
  EXPECT_NEAR(at(W / 4, H / 2, 1.0), 0.018, 0.001);
  EXPECT_NEAR(at(3 * W / 4, H / 2, 1.0), 0.0138, 0.001);
  EXPECT_NEAR(at(W / 2, 3 * H / 4, 2.0), 0.0458, 0.001);
  EXPECT_NEAR(at(W / 2, H / 2, 2.0), 0.00907, 0.001);
  // Linear in the range between them, the table's value beyond.
  EXPECT_NEAR(at(W / 2, 3 * H / 4, 1.5), (-0.11187 + 0.0458) / 2, 0.001);
  EXPECT_DOUBLE_EQ(at(W / 2, 3 * H / 4, 3.0), at(W / 2, 3 * H / 4, 2.0));
  // Beyond the points the value at the point holds: the bottom row reads as the bottom point.
  EXPECT_NEAR(at(W / 2, H - 1, 1.0), -0.11187, 0.001);
}

namespace {
// One form of the bias at `amplitude` over `rays`, its random field (smooth) drawn from `seed`.
SensorBias bias_of(const RayTable& rays, BiasForm form, double amplitude, std::uint64_t seed = 1) {
  BiasParams p;
  p.form = form;
  p.amplitude = amplitude;
  return SensorBias(rays, p, seed);
}
}  // namespace

TEST(SensorBias, RowsGrowDownTheImageAndTheSmoothFieldReachesItsAmplitude) {
  const RayTable rays = pinhole_ray_table();
  const SensorBias rows = bias_of(rays, BiasForm::Rows, 0.014);
  EXPECT_NEAR(rows.at(0, 1.0), 0.0, 0.0001);
  EXPECT_NEAR(rows.at(rays.rays.size() - 1, 3.0), 0.014, 0.0001);
  EXPECT_NEAR(rows.at(std::size_t(rays.height / 2) * rays.width, 2.0), 0.007, 0.0001);
  const SensorBias a = bias_of(rays, BiasForm::Smooth, 0.014, 1), b = bias_of(rays, BiasForm::Smooth, 0.014, 2);
  double largest = 0, differ = 0, step = 0;
  for (std::size_t i = 0; i < rays.rays.size(); ++i) {
    largest = std::max(largest, std::abs(a.at(i, 1.0)));
    differ = std::max(differ, std::abs(a.at(i, 1.0) - b.at(i, 1.0)));
    if (i % rays.width) step = std::max(step, std::abs(a.at(i, 1.0) - a.at(i - 1, 1.0)));
  }
  EXPECT_NEAR(largest, 0.014, 1e-6);
  EXPECT_GT(differ, 0.003);  // another seed, another field
  EXPECT_LT(step, 0.001);   // smooth: under half a millimetre from one pixel to the next
}

TEST(SensorBias, ScaleGrowsWithTheRangeAndTheWiggleRepeatsOverItsPeriod) {
  const RayTable rays = pinhole_ray_table();
  const SensorBias scale = bias_of(rays, BiasForm::Scale, 0.014);
  EXPECT_NEAR(scale.at(0, 2.0), 0.014, 1e-9);
  EXPECT_NEAR(scale.at(rays.rays.size() - 1, 1.0), 0.007, 1e-9);  // the same at every pixel
  const SensorBias wiggle = bias_of(rays, BiasForm::Wiggle, 0.014);  // BiasParams' period: 1.2 m
  EXPECT_NEAR(wiggle.at(0, 0.3), 0.014, 1e-9);   // a quarter period: the crest
  EXPECT_NEAR(wiggle.at(0, 0.9), -0.014, 1e-9);  // three quarters: the trough
  EXPECT_NEAR(wiggle.at(rays.rays.size() - 1, 1.2 + 0.3), wiggle.at(0, 0.3), 1e-9);
  EXPECT_NEAR(wiggle.at(0, 1.2), 0.0, 1e-9);
}

// A robot whose base frame is not at its underside (a mount's plate reaching 4 cm below it): stand: foot puts the
// underside at the position's height, origin (the default) the base frame's origin; a word other than these two
// is refused at its line.
TEST(CellDescription, StandFootPutsTheBaseLinksUndersideOnThePosition) {
  RobotModel robot;
  robot.base_frame = "mount";
  RobotLink mount{"mount", Eigen::Isometry3d::Identity(), {}};
  LinkShape plate;
  plate.kind = LinkShape::Kind::Box;
  plate.size = {0.3, 0.3, 0.08};  // centred on the origin: 4 cm below it
  mount.shapes.push_back(plate);
  mount.on_base = true;
  RobotLink arm{"arm", Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.5)), {plate}};  // below the foot: not it
  robot.links = {mount, arm};
  const std::string floor = "floor: {size: [4, 4]}\n";
  const Scene at_origin = build_scene(parse_cell(floor + "robot: {position: [0, 0, 0.75]}\n", "c.yaml"), &robot);
  EXPECT_NEAR(at_origin.cell.cell_from_base.translation().z(), 0.75, 1e-12);
  const Scene on_foot =
      build_scene(parse_cell(floor + "robot: {position: [0, 0, 0.75], rpy: [0, 0, 30], stand: foot}\n", "c.yaml"), &robot);
  EXPECT_NEAR(on_foot.cell.cell_from_base.translation().z(), 0.79, 1e-6);
  try {
    parse_cell(floor + "robot: {position: [0, 0, 0], stand: feet}\n", "c.yaml");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "c.yaml:2:37: robot.stand: 'feet' is neither origin (the base frame's origin at the "
                           "position) nor foot (the underside of the base link and the links fixed below it there)");
  }
  // A base link with no geometry whose pedestal is a link fixed to it (Baxter's torso and pedestal): the pedestal's
  // underside, 6 cm lower, is the foot.
  robot.links[0].shapes.clear();
  RobotLink pedestal{"pedestal", Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.02)), {plate}};
  pedestal.on_base = true;
  robot.links.push_back(pedestal);
  const Scene on_pedestal = build_scene(parse_cell(floor + "robot: {position: [0, 0, 0.75], stand: foot}\n", "c.yaml"), &robot);
  EXPECT_NEAR(on_pedestal.cell.cell_from_base.translation().z(), 0.81, 1e-6);
  robot.links.pop_back();
  EXPECT_THROW(build_scene(parse_cell(floor + "robot: {position: [0, 0, 0], stand: foot}\n", "c.yaml"), &robot), Error);
}
