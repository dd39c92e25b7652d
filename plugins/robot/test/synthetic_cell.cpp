#include "synthetic_cell.hpp"

#include <cstdlib>
#include <random>

#include "sampling.hpp"

namespace cellmap::robot::test {
namespace fs = std::filesystem;

fs::path shared_data() {
  if (const char* src = std::getenv("CELLMAP_SOURCE_DIR")) return fs::path(src) / "tests" / "data";
  return fs::path("tests") / "data";
}
fs::path robots_dir() { return shared_data() / "robots" / "example-robot-data"; }
fs::path ur5_urdf() { return robots_dir() / "robots/ur_description/urdf/ur5_robot.urdf"; }
fs::path panda_urdf() { return robots_dir() / "robots/panda_description/urdf/panda.urdf"; }
PackageLookup example_packages() {
  PackageLookup l;
  l.packages["example-robot-data"] = fs::absolute(robots_dir()).lexically_normal().string();
  l.use_ros_package_path = false;
  return l;
}

namespace {
struct Box {
  Eigen::Isometry3d pose;
  Eigen::Vector3d size;
};

// Slab test: does the segment p -> eye pass through the box?
bool segment_hits(const Box& b, const Eigen::Vector3d& p, const Eigen::Vector3d& eye) {
  const Eigen::Isometry3d inv = b.pose.inverse();
  const Eigen::Vector3d o = inv * p, d = inv.linear() * (eye - p), h = b.size / 2;
  double t0 = 1e-6, t1 = 1.0;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      if (std::abs(o[a]) > h[a]) return false;
      continue;
    }
    double ta = (-h[a] - o[a]) / d[a], tb = (h[a] - o[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

Box make_box(double x, double y, double z, double yaw, double sx, double sy, double sz) {
  Box b;
  b.pose = Eigen::Translation3d(x, y, z) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  b.size = Eigen::Vector3d(sx, sy, sz);
  return b;
}
}  // namespace

Cell make_cell(const RobotModel& robot, const CellOptions& opt) {
  const double table_z = opt.base_in_map.translation().z();
  const Eigen::Vector2d bxy = opt.base_in_map.translation().head<2>();
  std::vector<Box> boxes = {
      make_box(0, 0, -0.01, 0, 3.5, 3.5, 0.02),                                          // floor
      make_box(bxy.x() - 0.1, bxy.y() + 0.05, table_z / 2, 0.1, 1.3, 0.9, table_z),      // table
      make_box(bxy.x() - 0.45, bxy.y() + 0.3, table_z + 0.1, 0.3, 0.2, 0.3, 0.2),        // boxes on the table
      make_box(bxy.x() + 0.35, bxy.y() - 0.3, table_z + 0.06, -0.2, 0.15, 0.15, 0.12),
      make_box(bxy.x() + 0.9, bxy.y() + 0.8, 0.25, 0.5, 0.5, 0.4, 0.5),                  // crate on the floor
  };
  std::vector<Box> occluders;
  if (opt.occluder) {
    // A post between the headset and the robot, hiding a vertical band of it.
    const Eigen::Vector3d mid = 0.55 * opt.base_in_map.translation() + 0.45 * opt.eye;
    occluders.push_back(make_box(mid.x(), mid.y(), table_z + 0.25, 0.4, 0.12, 0.12, 0.5));
  }
  // Scene surfaces and the robot are sampled by the same sampler the model uses, with other seeds.
  RobotModel scene;
  scene.base_frame = "map";
  for (const auto* list : {&boxes, &occluders})
    for (const auto& b : *list) {
      RobotLink l;
      l.pose = b.pose;
      LinkShape s;
      s.kind = LinkShape::Kind::Box;
      s.size = b.size;
      l.shapes.push_back(s);
      scene.links.push_back(l);
    }
  auto env = sample_robot(scene, opt.map_density, opt.seed * 31 + 1);
  auto rob = sample_robot(robot, opt.map_density, opt.seed * 31 + 2);

  std::mt19937_64 rng(opt.seed);
  std::normal_distribution<double> noise(0.0, opt.noise);
  Cell cell;
  cell.base_in_map = opt.base_in_map;
  cell.map.frame = "map";
  auto add = [&](const Eigen::Vector3d& p, const Eigen::Vector3d& n, bool is_robot) {
    if (n.dot(opt.eye - p) <= 0) return;  // faces away from the headset
    for (const auto& b : occluders)
      if (segment_hits(b, p, opt.eye)) return;
    // Boxes hide what is behind them (the robot's base behind a box, the table under a box).
    for (std::size_t k = 1; k < boxes.size(); ++k)
      if (segment_hits(boxes[k], p + 0.003 * n, opt.eye)) return;
    const Eigen::Vector3d e(noise(rng), noise(rng), noise(rng));
    cell.map.points.push_back((p + e).cast<float>());
    cell.is_robot.push_back(is_robot);
  };
  for (std::size_t i = 0; i < env->size(); ++i) add(env->points[i].cast<double>(), env->normals[i].cast<double>(), false);
  for (std::size_t i = 0; i < rob->size(); ++i)
    add(opt.base_in_map * rob->points[i].cast<double>(), opt.base_in_map.linear() * rob->normals[i].cast<double>(),
        true);
  return cell;
}

void pose_error(const Eigen::Isometry3d& base_from_map, const Eigen::Isometry3d& truth, double& metres,
                double& degrees) {
  const Eigen::Isometry3d d = base_from_map * truth;  // identity when exact
  metres = d.translation().norm();
  degrees = Eigen::AngleAxisd(d.linear()).angle() * 180.0 / M_PI;
}

}  // namespace cellmap::robot::test
