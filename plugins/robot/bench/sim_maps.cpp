#include "sim_maps.hpp"

#include <unordered_map>

#include "bvh.hpp"
#include "cell_description.hpp"
#include "mesh_sampling.hpp"
#include "simulate.hpp"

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
                      std::uint64_t seed, int threads, bool range_bias) {
  const sim::CellDescription cell = sim::parse_cell(kCell, "trial_cell.yaml");
  sim::SimParams p;
  p.seed = seed;
  p.walk.frames = frames;
  if (!range_bias) p.noise.bias_center = p.noise.bias_edge = 0;
  p.mesh.error = mesh_errors.empty() ? 0.0 : mesh_errors.front();
  const sim::SimResult r = sim::simulate(cell, &robot, p, threads);
  SimMaps out;
  const Eigen::Isometry3d cell_from_world = r.world_from_cell.inverse();
  out.base_in_map = cell_from_world * r.world_from_base;

  std::vector<Eigen::Vector3f> pts;
  for (std::size_t f = 0; f < r.frames.size(); ++f) {
    const Eigen::Isometry3f T = (cell_from_world * r.cameras_reported[f]).cast<float>();
    const auto& depth = r.frames[f].depth;
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const float range = depth[i] * 0.001f;
      if (depth[i] == 0 || range < 1.0f || range > 3.3f || r.rays.rays[i].isZero()) continue;
      pts.push_back(T * (r.rays.rays[i] * range));
    }
  }
  out.raw_depth = voxel_centroids(pts, 0.01);

  // The walk's true camera poses in the cell frame decide what the mesh covers, as in simulate().
  std::vector<Eigen::Isometry3d> cams;
  for (const auto& c : r.cameras_true) cams.push_back(cell_from_world * c);
  const sim::Bvh bvh(r.scene.mesh);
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
  }
  return out;
}

}  // namespace cellmap::robot::bench
