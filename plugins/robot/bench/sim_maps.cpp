#include "sim_maps.hpp"

#include <algorithm>
#include <unordered_map>

#include <Eigen/Geometry>

#include "bvh.hpp"
#include "cell_description.hpp"
#include "mesh_sampling.hpp"
#include "cellmap/kit/kdtree.hpp"
#include "sampling.hpp"
#include "simulate.hpp"
#include "cellmap/error.hpp"
#include "spatial_mesh.hpp"

namespace cellmap::robot::bench {

namespace {
const char* kCell = R"(name: trial_cell
floor: {size: [5, 5], center: [0.4, 0], thickness: 0.05}
walls: {height: 2.5, thickness: 0.1, sides: [x_max, y_max]}
tables:
  - {name: stand, position: [0, 0, 0], size: [0.6, 0.6, 0.7], top_thickness: 0.04, leg_width: 0.05}
  - {name: table, position: [0.95, 0, 0], size: [0.9, 1.0, 0.75], top_thickness: 0.04, leg_width: 0.05}
objects:
  - {name: cuboid, type: box, size: [0.2, 0.2, 0.3], position: [0.7, 0.25, 0], on: table, yaw: 15}
  - {name: can, type: cylinder, radius: 0.06, height: 0.25, position: [1.2, -0.25, 0], on: table}
  - {name: bar, type: bar, from: [0.6, -0.35, 0.02], to: [1.3, 0.35, 0.35], width: 0.03, on: table}
  - {name: crate, type: box, size: [0.5, 0.4, 0.4], position: [-0.9, 1.2, 0], yaw: -10}
robot: {position: [0, 0, 0.7], yaw: 20}
)";

struct KeyHash {
  std::size_t operator()(const Eigen::Vector3i& k) const {
    return (static_cast<std::size_t>(k.x()) * 73856093u) ^ (static_cast<std::size_t>(k.y()) * 19349663u) ^
           (static_cast<std::size_t>(k.z()) * 83492791u);
  }
};
// The rigid transform taking `from` to `to` (pairs), least squares, one weight per 1 cm cell of `from` so a
// surface seen in many frames counts as much as the map's voxel grid lets it.
Shown rigid_fit(const std::vector<Eigen::Vector3d>& from, const std::vector<Eigen::Vector3d>& to,
                const Eigen::Isometry3d& truth) {
  std::unordered_map<Eigen::Vector3i, std::pair<Eigen::Matrix<double, 6, 1>, int>, KeyHash> cells;
  for (std::size_t i = 0; i < from.size(); ++i) {
    auto& c = cells[(from[i] * 100).array().floor().cast<int>().matrix()];
    if (c.second == 0) c.first.setZero();
    c.first << c.first.head<3>() + from[i], c.first.tail<3>() + to[i];
    ++c.second;
  }
  Eigen::Matrix3Xd a(3, cells.size()), b(3, cells.size());
  long k = 0;
  for (const auto& [key, c] : cells) {
    a.col(k) = c.first.head<3>() / c.second;
    b.col(k++) = c.first.tail<3>() / c.second;
  }
  Shown s;
  s.full = Eigen::Isometry3d(Eigen::Matrix4d(Eigen::umeyama(a, b, false))) * truth;
  const Eigen::Vector3d ca = a.rowwise().mean(), cb = b.rowwise().mean();
  double sn = 0, cs = 0;
  for (long i = 0; i < a.cols(); ++i) {
    const Eigen::Vector3d u = a.col(i) - ca, v = b.col(i) - cb;
    sn += u.x() * v.y() - u.y() * v.x();
    cs += u.x() * v.x() + u.y() * v.y();
  }
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.linear() = Eigen::AngleAxisd(std::atan2(sn, cs), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  up.translation() = cb - up.linear() * ca;
  s.upright = up * truth;
  return s;
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}
}  // namespace

PointCloud voxel_centroids(const std::vector<Eigen::Vector3f>& pts, double leaf) {
  std::unordered_map<Eigen::Vector3i, std::pair<Eigen::Vector3d, int>, KeyHash> cells;
  const float inv = static_cast<float>(1.0 / leaf);
  for (const auto& p : pts) {
    auto& c = cells[(p * inv).array().floor().cast<int>().matrix()];
    if (c.second == 0) c.first.setZero();
    c.first += p.cast<double>();
    ++c.second;
  }
  PointCloud out;
  out.frame = "map";
  out.points.reserve(cells.size());
  for (const auto& [k, c] : cells) out.points.push_back((c.first / c.second).cast<float>());
  return out;
}

SimMaps simulate_maps(const RobotModel& robot, const std::vector<double>& mesh_errors, int fields, int frames,
                      std::uint64_t seed, int threads, bool range_bias, bool calibrate) {
  const sim::CellDescription cell = sim::parse_cell(kCell, "trial_cell.yaml");
  sim::SimParams p;
  p.seed = seed;
  p.walk.frames = frames;
  if (!range_bias) p.noise.bias.form = sim::BiasForm::None;
  p.mesh.error = mesh_errors.empty() ? 0.0 : mesh_errors.front();
  const auto kept = std::make_shared<const sim::SimResult>(sim::simulate(cell, &robot, p, threads));
  const sim::SimResult& r = *kept;
  SimMaps out;
  const Eigen::Isometry3d cell_from_world = r.world_from_cell.inverse();
  out.base_in_map = cell_from_world * r.world_from_base;

  // The recording as sim.cell hands it to the fuser (world frame, y up), for the floor calibration.
  const auto seq = sim::depth_sequence(kept);
  if (calibrate) {
    out.raw_calibration = mapping::calibrate_on_floor(*seq, {}, threads);
    if (!out.raw_calibration.refusal.empty()) throw Error("calibrate_range floor: " + out.raw_calibration.refusal);
  }
  const std::vector<float> correction = mapping::bias_table(*seq, out.raw_calibration.field.per_pixel(*seq));
  // The fuser's level_poses: each frame's height error, seen on the floor, off its pose.
  std::vector<Eigen::Isometry3d> reported = r.cameras_reported;
  if (calibrate)
    for (std::size_t f = 0; f < reported.size(); ++f)
      reported[f].translation().y() -= out.raw_calibration.frame_height_error[f];
  std::vector<Eigen::Vector3f> pts;
  for (std::size_t f = 0; f < r.frames.size(); ++f) {
    const Eigen::Isometry3f T = (cell_from_world * reported[f]).cast<float>();
    const auto& depth = r.frames[f].depth;
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const float range = depth[i] * 0.001f;
      if (depth[i] == 0 || range < 1.0f || range > 3.3f || r.rays.rays[i].isZero()) continue;
      pts.push_back(T * (r.rays.rays[i] * (range - correction[i])));
    }
  }
  out.raw_depth = voxel_centroids(pts, 0.01);

  // Every robot pixel (every 2nd pixel of every 2nd frame) without the random noise: the true hit and where the
  // map put it (the range bias along the ray, unprojected with the reported pose).
  const sim::Bvh bvh(r.scene.mesh);
  const auto& groups = r.scene.mesh.group_names;
  const auto robot_group = static_cast<std::uint32_t>(std::find(groups.begin(), groups.end(), "robot") - groups.begin());
  {
    std::vector<Eigen::Vector3d> from, to;
    const double cos_grazing = std::cos(p.noise.grazing_deg * M_PI / 180);
    const sim::SensorBias bias(r.rays, p.noise.bias, p.seed);
    for (std::size_t f = 0; f < r.frames.size(); f += 2) {
      const Eigen::Isometry3d cam = cell_from_world * r.cameras_true[f], rep = cell_from_world * reported[f];
      for (std::size_t i = 0; i < r.rays.rays.size(); i += 2) {
        if (r.rays.rays[i].isZero()) continue;
        const Eigen::Vector3d ray = r.rays.rays[i].cast<double>(), d = cam.linear() * ray;
        const sim::Hit h = bvh.intersect(cam.translation().cast<float>(), d.cast<float>(), 5.0f);
        if (!h.hit || r.scene.mesh.triangle_group[h.triangle] != robot_group) continue;
        if (std::abs(bvh.normal(h.triangle).cast<double>().dot(d)) < cos_grazing) continue;
        const double range = h.t + bias.at(i, h.t) - correction[i];
        if (range < 1.0 || range > 3.3) continue;
        from.push_back(cam.translation() + h.t * d);
        to.push_back(rep * (ray * range));
      }
    }
    out.raw_shown = rigid_fit(from, to, out.base_in_map);
  }

  // The true surface, for the meshes' distances: ground-truth points and normals in the cell frame.
  std::vector<Eigen::Vector3f> gt_pts, gt_nrm;
  for (std::size_t i = 0; i < r.ground_truth.size(); ++i) {
    gt_pts.push_back((cell_from_world.cast<float>() * r.ground_truth.points[i]));
    gt_nrm.push_back(cell_from_world.linear().cast<float>() * r.ground_truth.normals[i]);
  }
  const kit::KdTree gt_tree(gt_pts);
  const auto robot_cloud = sample_robot(robot, 20000, 1);

  // The walk's true camera poses in the cell frame decide what the mesh covers, as in simulate().
  std::vector<Eigen::Isometry3d> cams;
  for (const auto& c : r.cameras_true) cams.push_back(cell_from_world * c);
  for (double e : mesh_errors)
    for (int f = 0; f < fields; ++f) {
      sim::SpatialMeshParams mp = p.mesh;
    mp.error = e;
    // Each realisation its own error field: one field is one map, and the field at the robot sets its error.
    TriangleMesh mesh = sim::spatial_mesh(r.scene, bvh, cams, r.rays, mp, p.seed + 1000 * f);
    mapping::SampleOptions so;
    const auto areas = mapping::measure_areas(mesh, threads, "spatial mesh");
    so.count = mapping::count_for_density(areas.total, 40000);
    so.seed = 1;
    const PointCloud s = mapping::sample_mesh(mesh, areas, so, threads, "spatial mesh");
    out.meshes[e].push_back(voxel_centroids(s.points, 0.01));
    const PointCloud& map = out.meshes[e].back();

    const sim::MeshErrorField field(e, p.seed + 1000 * f);
    MeshQuality q;
    double vv = 0, nn = 0, cc = 0;
    for (std::size_t i = 0; i < gt_pts.size(); ++i) {
      const Eigen::Vector3d d = field(gt_pts[i].cast<double>());
      vv += d.squaredNorm();
      nn += std::pow(d.dot(gt_nrm[i].cast<double>()), 2);
    }
    q.vector_rms = std::sqrt(vv / gt_pts.size());
    q.normal_rms = std::sqrt(nn / gt_pts.size());
    std::vector<double> c2c, near;
    const Eigen::Vector3f base = out.base_in_map.translation().cast<float>();
    for (const auto& x : map.points) {
      const auto hit = gt_tree.nearest(x);
      const double dist = std::abs(gt_nrm[hit.index].dot(x - gt_pts[hit.index]));
      c2c.push_back(dist);
      cc += dist * dist;
      if ((x - base).norm() < 1.0) near.push_back(dist);
    }
    q.c2c_rms = std::sqrt(cc / c2c.size());
    q.c2c_median = median_of(c2c);
    q.c2c_median_robot = median_of(near);
    out.quality[e].push_back(q);

    // The robot's true points the map holds (a map point within 1 cm of where the field put them).
    const kit::KdTree map_tree(map.points);
    std::vector<Eigen::Vector3d> from, to;
    for (const auto& pb : robot_cloud->points) {
      const Eigen::Vector3d x = out.base_in_map * pb.cast<double>(), y = x + field(x);
      if (map_tree.nearest(y.cast<float>(), 1e-4f).index < 0) continue;
      from.push_back(x);
      to.push_back(y);
    }
    out.mesh_shown[e].push_back(rigid_fit(from, to, out.base_in_map));
  }
  return out;
}

}  // namespace cellmap::robot::bench
