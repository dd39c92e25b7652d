#include "simulate.hpp"

#include <chrono>

#include "cellmap/error.hpp"
#include "ground_truth.hpp"

namespace cellmap::sim {

SimResult simulate(const CellDescription& cell, const RobotModel* robot, const SimParams& p, int threads,
                   const std::function<void(double)>& progress) {
  SimResult r;
  r.scene = build_scene(cell, robot);
  r.rays = p.calibration ? load_ray_table(*p.calibration) : pinhole_ray_table();
  const Bvh bvh(r.scene.mesh);
  const auto cams = walk(r.scene, p.walk);
  r.world_from_cell = hololens_world(cams.front());
  r.world_from_base = r.world_from_cell * r.scene.cell.cell_from_base;  // the scene's: stand: foot moves it
  const auto reported = p.pose_noise ? perturb_poses(cams, p.pose_error, p.seed) : cams;
  const auto interval = static_cast<std::int64_t>(1e7 / p.fps);
  for (std::size_t i = 0; i < cams.size(); ++i) {
    r.cameras_true.push_back(r.world_from_cell * cams[i]);
    r.cameras_reported.push_back(r.world_from_cell * reported[i]);
    r.ticks.push_back(p.start_ticks + static_cast<std::int64_t>(i) * interval);
  }

  const auto t0 = std::chrono::steady_clock::now();
  const SensorBias bias(r.rays, p.noise.bias, p.seed);
  r.frames.resize(cams.size());
  std::size_t done = 0;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
  for (long i = 0; i < static_cast<long>(cams.size()); ++i) {
    r.frames[i] = render_frame(bvh, r.rays, cams[i], p.noise, bias, p.seed, static_cast<std::uint64_t>(i));
#pragma omp critical
    {
      ++done;
      if (progress) progress(0.8 * double(done) / double(cams.size()));
    }
  }
  r.render_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const auto& f : r.frames) {
    r.flying += f.flying;
    for (auto d : f.depth) r.valid += d != 0;
  }

  r.spatial = spatial_mesh(r.scene, bvh, cams, r.rays, p.mesh, p.seed);
  transform_mesh(r.spatial, r.world_from_cell);
  r.spatial.frame = "world";
  if (progress) progress(0.9);
  r.scene_mesh = r.scene.mesh;
  transform_mesh(r.scene_mesh, r.world_from_cell);
  r.scene_mesh.frame = "world";
  r.ground_truth = ground_truth_cloud(r.scene, p.gt_spacing, p.seed);
  const Eigen::Matrix3f R = r.world_from_cell.linear().cast<float>();
  const Eigen::Affine3f T = r.world_from_cell.cast<float>();
  for (auto& q : r.ground_truth.points) q = T * q;
  for (auto& n : r.ground_truth.normals) n = R * n;
  r.ground_truth.frame = "world";
  r.objects = object_zones(r.scene);
  if (progress) progress(1.0);
  return r;
}

std::vector<RecordingFrame> recording_frames(const SimResult& r) {
  std::vector<RecordingFrame> out;
  // The device reports rig poses; the camera sits at rig_to_camera on the rig, so rig = camera * (rig->camera).
  for (std::size_t i = 0; i < r.frames.size(); ++i)
    out.push_back({r.ticks[i], r.cameras_reported[i] * r.rays.rig_to_camera, &r.frames[i]});
  return out;
}

std::shared_ptr<DepthSequence> depth_sequence(std::shared_ptr<const SimResult> r) {
  auto depth = std::make_shared<DepthSequence>();
  depth->width = r->rays.width;
  depth->height = r->rays.height;
  depth->rays = r->rays.rays;
  depth->frame = "world";
  for (std::size_t i = 0; i < r->frames.size(); ++i)
    depth->frames.push_back({r->ticks[i], r->cameras_reported[i], "sim.cell frame " + std::to_string(i)});
  depth->load = [r](std::size_t i, DepthImage& out) {
    if (i >= r->frames.size()) throw Error("sim.cell recording: frame " + std::to_string(i) + " does not exist");
    out.depth = r->frames[i].depth;
    out.brightness = r->frames[i].ab;
  };
  return depth;
}

}  // namespace cellmap::sim
