#include "cell_node.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <initializer_list>
#include <memory>
#include <vector>

#include "ground_truth.hpp"

namespace cellmap::sim {

NodeSpec CellNode::spec() {
  NodeSpec s("sim.cell", "Synthetic work cell: HoloLens 2 long-throw recording, spatial mesh and ground truth");
  s.describe(
       "Builds the cell a YAML description gives (floor, walls, tables, boxes, cylinders, bars; an optional robot "
       "wired into `robot` placed at the description's robot pose), walks a HoloLens 2 around it and renders the "
       "long-throw depth camera through a real ray table with the paper's noise model. Writes the recording in the "
       "StreamRecorder layout, a Device-Portal-like spatial mesh (OBJ, y up) and the ground truth.")
      .input(kRobot, "robot posed in its base frame, placed at the description's `robot` pose")
      .output(kDepth, "the rendered recording, poses with localisation error (world frame)")
      .output(kCloud, "ground truth: dense laser-like cloud of the scene (world frame)")
      .output(kMesh, "ground truth: scene mesh (world frame)")
      .output(kSpatialMesh, "the HoloLens-like spatial-mapping mesh (world frame)")
      .output(kTransform, "true robot base: the robot's base frame -> world")
      .output(kObjects, "ground-truth occupancy: every object part as a named zone (the robot's base frame)");
  return s;
}

void CellNode::params(ParamBinder& b) {
  auto& w = sim_.walk;
  auto& n = sim_.noise;
  const auto noise = [&n] { return n.enabled; };
  const auto pose_noise = [this] { return sim_.pose_noise; };
  const auto files = [this] { return write_files_; };
  b.input_path("description", description_).make_required().describe("cell description YAML");
  b.input_path("calibration", sim_.calibration).make_optional().describe(
      "hl2ss long-throw calibration folder (uv2xy.bin, extrinsics.bin); unset: a pinhole with the device's intrinsics");
  b.integer("seed", sim_.seed, 1).range(0, 1e9).describe("random seed of noise, localisation error and mesh error");
  b.integer("frames", w.frames, 90).range(1, 10000).describe("depth frames along the walk");
  b.real("fps", sim_.fps, 5.0).range(0.1, 60).with_unit("Hz").describe("frame rate (timestamps)");
  b.real("walk_radius", w.radius, 1.8).range(0.3, 20).with_unit("m").describe("distance of the walk from its centre");
  b.vector("walk_center", [&w](const std::vector<double>& c) {
     w.auto_center = false;
     w.center = {c[0], c[1]};
   }, {}, 2).make_optional().with_unit("m").describe("x y of the walk's centre in the cell frame; unset: centre of the objects and robot");
  b.real("head_height", w.head_height, 1.6).range(0.3, 3).with_unit("m").describe("head height above the floor");
  b.real("look_height", w.look_height, 0.5).range(-1, 3).with_unit("m").describe("height of the point the walker looks at");
  b.real("arc", w.arc_deg, 300).range(0, 720).with_unit("deg").describe("angle walked around the centre");
  b.real("start_angle", w.start_deg, 180).range(-360, 360).with_unit("deg").describe("start of the walk, about the centre from +x");
  b.real("head_sweep", w.sweep_deg, 25).range(0, 90).with_unit("deg").describe("left/right head scan amplitude (3 cycles; pitch ±12°, 2 cycles)");
  b.boolean("noise", n.enabled, true).describe("depth noise, bias, flying pixels and dropout; off: exact ranges (mm rounding stays)");
  b.real("range_std", n.range_std, 0.0025).range(0, 0.1).with_unit("m").describe("range noise standard deviation (Table I)")
      .when(noise);
  const auto form = [&n](std::initializer_list<BiasForm> forms) {
    return [&n, forms = std::vector<BiasForm>(forms)] {
      return n.enabled && std::find(forms.begin(), forms.end(), n.bias.form) != forms.end();
    };
  };
  b.choice("bias_form", n.bias.form, "radial",
           {{"radial", BiasForm::Radial}, {"table1", BiasForm::TableOne}, {"smooth", BiasForm::Smooth},
            {"rows", BiasForm::Rows}, {"scale", BiasForm::Scale}, {"wiggle", BiasForm::Wiggle},
            {"none", BiasForm::None}})
      .describe("the range bias's form: radial (bias_center + bias_edge ∝ squared ray angle), table1 (the paper's "
                "Table I, asymmetric and varying with range), smooth (a random low-frequency field over the image, at "
                "most bias_amplitude), rows (0 at the top row to bias_amplitude at the bottom), scale (a scale error of "
                "the range, the same at every pixel: bias_amplitude at 2 m), wiggle (a time-of-flight wiggling error, "
                "bias_amplitude * sin(2 pi range / bias_period) at every pixel), none")
      .when(noise);
  b.real("bias_center", n.bias.center, 0.005).range(-0.1, 0.1).with_unit("m").describe("range bias on the optical axis (Table II: 6 mm mean error)")
      .when(form({BiasForm::Radial}), "is read only with noise on and bias_form radial");
  b.real("bias_edge", n.bias.edge, 0.03).range(-0.2, 0.2).with_unit("m").describe("extra bias at the widest ray, ∝ (ray angle / max angle)² (Table I: cm-level towards the edges)")
      .when(form({BiasForm::Radial}), "is read only with noise on and bias_form radial");
  b.real("bias_amplitude", n.bias.amplitude, 0.014).range(-0.2, 0.2).with_unit("m")
      .describe("the largest bias of the smooth, rows and wiggle forms; the scale form's at 2 m")
      .when(form({BiasForm::Smooth, BiasForm::Rows, BiasForm::Scale, BiasForm::Wiggle}),
            "is read only with noise on and bias_form smooth, rows, scale or wiggle");
  b.real("bias_period", n.bias.period, 1.2).range(0.1, 20).with_unit("m")
      .describe("the range over which the wiggle form repeats")
      .when(form({BiasForm::Wiggle}), "is read only with noise on and bias_form wiggle");
  b.real("flying_start", n.flying_start, 3.3).range(0, 10).with_unit("m").describe("range beyond which flying pixels appear (Fig. 2)")
      .when(noise);
  b.real("flying_rate", n.flying_rate, 0.5).range(0, 10).with_unit("1/m").describe("fraction of pixels that fly per metre beyond flying_start")
      .when(noise);
  b.real("flying_std", n.flying_std, 0.15).range(0, 2).with_unit("m").describe("range error of a flying pixel")
      .when(noise);
  b.real("edge_flying", n.edge_flying, 0.15).range(0, 1).describe("probability a pixel at a depth jump mixes both surfaces")
      .when(noise);
  b.real("dropout", n.dropout, 0.002).range(0, 1).describe("fraction of pixels lost at random")
      .when(noise);
  b.real("min_range", n.min_range, 0.2).range(0, 10).with_unit("m").describe("nearest valid range")
      .check([&n] { return n.min_range < n.max_range; }, "min_range must be below max_range");
  b.real("max_range", n.max_range, 4.0).range(0.1, 20).with_unit("m").describe("farthest valid range");
  b.boolean("pose_noise", sim_.pose_noise, true).describe("localisation error on the reported poses");
  b.real("pose_jitter", sim_.pose_error.jitter_translation, 0.002).range(0, 1).with_unit("m").describe("per-frame position error, std per axis")
      .when(pose_noise);
  b.real("pose_jitter_rotation", sim_.pose_error.jitter_rotation_deg, 0.1).range(0, 10).with_unit("deg").describe("per-frame orientation error, std per axis")
      .when(pose_noise);
  b.real("pose_drift", sim_.pose_error.drift_translation, 0.0005).range(0, 0.1).with_unit("m").describe("random-walk position drift per frame, std per axis")
      .when(pose_noise);
  b.real("mesh_error", sim_.mesh.error, 0.05).range(0, 1).with_unit("m").describe("RMS vertex displacement of the spatial mesh (smooth field, 8 plane waves, 0.8–2.5 m wavelengths)");
  b.real("mesh_edge", sim_.mesh.edge, 0.12).range(0.01, 2).with_unit("m").describe("longest edge of the spatial mesh's triangles");
  b.real("gt_spacing", sim_.gt_spacing, 0.01).range(0.001, 0.5).with_unit("m").describe("point spacing of the ground-truth cloud");
  b.choice("layout", layout_, "folder", {{"folder", RecordingLayout::Folder}, {"tar", RecordingLayout::Tar}, {"both", RecordingLayout::Both}})
      .describe("recording as the converter leaves it (folder `Depth Long Throw/`), as the device writes it (`Depth Long Throw.tar`), or both");
  b.boolean("write_files", write_files_, true).describe("write the recording, mesh and ground-truth files; off: in-memory outputs only");
  b.output_path("recording", recording_, "recording").describe("recording folder")
      .when(files);
  b.output_path("spatial_mesh_file", spatial_mesh_, "spatial_mesh.obj").describe("spatial mesh OBJ")
      .when(files);
  b.output_path("gt_mesh", gt_mesh_, "ground_truth/scene.obj").describe("ground-truth scene mesh OBJ (world frame)")
      .when(files);
  b.output_path("gt_cloud", gt_cloud_, "ground_truth/scene.pcd").describe("ground-truth cloud, .pcd or .ply (world frame)")
      .when(files)
      .check([this] {
        const auto ext = std::filesystem::path(gt_cloud_).extension();
        return ext == ".pcd" || ext == ".ply";
      }, "gt_cloud must end in .pcd or .ply");
  b.output_path("gt_pose", gt_pose_, "ground_truth/robot_pose.yaml").describe("true robot base pose YAML")
      .when(files);
  b.output_path("gt_objects", gt_objects_, "ground_truth/objects.yaml").describe("ground-truth object occupancy YAML (the robot's base frame)")
      .when(files);
}

namespace {

// The true range bias where mapping.depth_fuser reports its estimate: the image centre and halfway from it to each
// edge, at 1 m and 2 m; and the largest over the image.
void report_bias(Context& ctx, const RayTable& rays, const SensorBias& bias) {
  struct Point {
    const char* name;
    double col, row;
  };
  const Point points[] = {{"centre", 0.5, 0.5}, {"top", 0.5, 0.25}, {"bottom", 0.5, 0.75}, {"left", 0.25, 0.5},
                          {"right", 0.75, 0.5}};
  for (const auto& p : points) {
    const std::size_t i = static_cast<std::size_t>(p.row * rays.height) * rays.width + static_cast<std::size_t>(p.col * rays.width);
    ctx.metric(std::string("bias_") + p.name, bias.at(i, 1.0));
    ctx.metric(std::string("bias_") + p.name + "_2m", bias.at(i, 2.0));
  }
  double largest = 0;
  for (std::size_t i = 0; i < rays.rays.size(); ++i)
    if (rays.rays[i].squaredNorm() > 0) largest = std::max({largest, std::abs(bias.at(i, 1.0)), std::abs(bias.at(i, 2.0))});
  ctx.metric("bias_max", largest);
}

}  // namespace

void CellNode::initialize() { sim_.mesh.max_range = sim_.noise.max_range; }

void CellNode::run(Context& ctx) {
  const CellDescription cell = load_cell(description_);
  const auto robot = ctx.input(kRobot);
  auto r = std::make_shared<SimResult>(
      simulate(cell, robot.get(), sim_, ctx.threads(), [&](double f) { ctx.progress(0.8 * f); }));

  if (!recording_.empty()) write_recording(ctx.stage_file(recording_), r->rays, recording_frames(*r), layout_);
  if (!spatial_mesh_.empty())
    write_obj(r->spatial, ctx.stage_file(spatial_mesh_), "spatial mapping mesh of cell '" + cell.name + "' (sim.cell), y up, metres");
  if (!gt_mesh_.empty()) write_obj(r->scene_mesh, ctx.stage_file(gt_mesh_), "ground-truth scene of cell '" + cell.name + "' (sim.cell), world frame, y up");
  if (!gt_cloud_.empty()) write_cloud(r->ground_truth, ctx.stage_file(gt_cloud_), std::filesystem::path(gt_cloud_).extension().string());
  if (!gt_pose_.empty()) write_pose_yaml(r->world_from_base, r->world_from_cell, r->scene.base_frame, ctx.stage_file(gt_pose_));
  if (!gt_objects_.empty()) write_objects_yaml(r->scene, ctx.stage_file(gt_objects_));
  ctx.progress(1.0);

  auto depth = depth_sequence(r);

  auto tf = std::make_shared<RigidTransform>();
  tf->transform = r->world_from_base;
  tf->source_frame = r->scene.base_frame;
  tf->target_frame = "world";

  ctx.metric("frames", static_cast<std::int64_t>(r->frames.size()));
  ctx.metric("valid_fraction", double(r->valid) / double(r->frames.size() * r->rays.rays.size()));
  ctx.metric("flying_pixels", static_cast<std::int64_t>(r->flying));
  ctx.metric("render_seconds", r->render_seconds);
  ctx.metric("scene_triangles", static_cast<std::int64_t>(r->scene.mesh.triangles.size()));
  if (cell.has_robot)  // stand: foot's lift along the base's z (0 with stand: origin)
    ctx.metric("robot_lift", (r->scene.cell.cell_from_base.translation() - cell.cell_from_base.translation())
                                 .dot(cell.cell_from_base.linear().col(2)));
  ctx.metric("gt_points", static_cast<std::int64_t>(r->ground_truth.size()));
  ctx.metric("spatial_triangles", static_cast<std::int64_t>(r->spatial.triangles.size()));
  ctx.metric("spatial_objects", static_cast<std::int64_t>(r->spatial.group_names.size()));
  ctx.metric("objects", static_cast<std::int64_t>(cell.objects.size()));
  if (sim_.noise.enabled) report_bias(ctx, r->rays, SensorBias(r->rays, sim_.noise.bias, sim_.seed));

  ctx.output(kDepth, depth);
  ctx.output(kCloud, std::make_shared<PointCloud>(r->ground_truth));
  ctx.output(kMesh, std::make_shared<TriangleMesh>(r->scene_mesh));
  ctx.output(kSpatialMesh, std::make_shared<TriangleMesh>(r->spatial));
  ctx.output(kTransform, tf);
  ctx.output(kObjects, std::make_shared<ZoneSet>(r->objects));
}

}  // namespace cellmap::sim
