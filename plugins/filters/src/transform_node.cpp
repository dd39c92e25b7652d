#include "transform_node.hpp"

#include <fmt/format.h>

namespace cellmap::filters {

NodeSpec TransformNode::spec() {
  return NodeSpec("filter.transform", "Rigid transform of a cloud and/or a mesh, with frame presets")
      .per_frame()
      .describe("Applies p' = T_input * T_given * T_preset * p: first the preset (y_up_to_z_up turns HoloLens "
                "world coordinates, right-handed y-up with -z forward, into the z-up cell frame: (x, y, z) -> "
                "(x, -z, y)), then the given transform (translation with rpy or quaternion, or a 4x4 matrix), "
                "then the transform wired into the optional 'transform' input. Wire a cloud, a mesh, scans or "
                "any of them together; an output whose input is not wired is published empty. Scans whose points "
                "are the wired cloud (the depth fuser's two outputs) share the transformed cloud instead of a "
                "second copy.")
      .input(kCloud, "points to transform")
      .input(kMesh, "mesh to transform (e.g. a HoloLens spatial-mapping mesh)")
      .input(kScans, "scans with their sensor origins (mapping.depth_fuser), for ray casting")
      .input(kTransform, "applied last, e.g. a registration result")
      .output(kCloudOut, "transformed points (empty when no cloud is wired)")
      .output(kMeshOut, "transformed mesh (empty when no mesh is wired)")
      .output(kScansOut, "transformed scans and origins (empty when no scans are wired)");
}

void TransformNode::params(ParamBinder& b) {
  const auto no_matrix = [this] { return !matrix_; };
  const char* with_matrix = "cannot be set together with matrix";
  b.choice("preset", [this](const std::string& s) { preset_ = preset_transform(s); }, "none",
           {"none", "y_up_to_z_up", "z_up_to_y_up"})
      .describe("frame change applied first");
  b.vector("translation", translation_, {0, 0, 0}, 3).with_unit("m").describe("translation of the given transform")
      .when(no_matrix, with_matrix);
  b.vector("rpy", rpy_, {0, 0, 0}, 3).with_unit("rad").describe(
       "roll, pitch, yaw of the given transform, R = Rz(yaw) Ry(pitch) Rx(roll); not with quaternion")
      .when(no_matrix, with_matrix)
      .when([this] { return !quaternion_set_; }, "cannot be set together with quaternion");
  b.vector("quaternion", [this](const std::vector<double>& q) {
     const Eigen::Quaterniond qq(q[3], q[0], q[1], q[2]);
     if (!(qq.norm() > 1e-9)) throw Error("quaternion has zero length");
     quaternion_ = qq.normalized();
   }, {0, 0, 0, 1}, 4)
      .describe("rotation of the given transform as [x, y, z, w] (normalised); not with rpy")
      .mark_set(quaternion_set_)
      .when(no_matrix, with_matrix)
      .when([this] { return quaternion_set_; });
  b.vector("matrix", [this](const std::vector<double>& v) { matrix_ = rigid_from_rows(v, "the matrix"); }, {}, 16)
      .make_optional()
      .describe("the given transform as a row-major 4x4 (translation in m); not with translation, rpy or quaternion");
  b.string("frame", [this](const std::string& f) { if (!f.empty()) frame_ = f; }, "")
      .describe("frame name of the outputs; empty: the wired transform's target frame (a registration's: the robot "
                "base), without one the input's");
  nan_param(b, nan_);
}

void TransformNode::initialize() {
  Eigen::Isometry3d given = Eigen::Isometry3d::Identity();
  if (matrix_) {
    given = *matrix_;
  } else {
    given.translation() = translation_;
    given.linear() = quaternion_ ? quaternion_->toRotationMatrix() : rotation_rpy(rpy_[0], rpy_[1], rpy_[2]);
  }
  transform_ = given * preset_;
}

TransformNode::Moved TransformNode::move(Context& ctx) const {
  auto cloud_in = ctx.input(kCloud);
  auto mesh_in = ctx.input(kMesh);
  auto scans_in = ctx.input(kScans);
  if (!cloud_in && !mesh_in && !scans_in) throw Error("filter.transform: wire a 'cloud', a 'mesh' or a 'scans' input");
  Eigen::Isometry3d t = transform_;
  std::optional<std::string> frame = frame_;
  if (auto tin = ctx.input(kTransform)) {
    t = tin->transform * t;
    if (!frame) frame = tin->target_frame;
  }
  auto cloud = std::make_shared<PointCloud>();
  bool cloud_is_scans = false;  // the transformed cloud is also the scans' points
  if (cloud_in) {
    std::size_t dropped = 0;
    auto in = usable_cloud(cloud_in, kCloud.name(), nan_, &dropped);
    cloud_is_scans = scans_in && scans_in->cloud.get() == cloud_in.get() && dropped == 0;
    *cloud = transform_cloud(*in, t, ctx.threads());
    ctx.metric("points", static_cast<std::int64_t>(cloud->size()));
    ctx.metric("nan_dropped", static_cast<std::int64_t>(dropped));
  }
  auto mesh = std::make_shared<TriangleMesh>();
  if (mesh_in) {
    mesh_in->check_consistent("input 'mesh'");
    if (mesh_in->vertices.empty()) throw Error("input 'mesh' has no vertices");
    for (std::size_t i = 0; i < mesh_in->vertices.size(); ++i)
      if (!mesh_in->vertices[i].allFinite())
        throw Error(fmt::format("input 'mesh': vertex {} is not finite", i));
    *mesh = transform_mesh(*mesh_in, t);
    ctx.metric("vertices", static_cast<std::int64_t>(mesh->vertices.size()));
  }
  if (frame) {
    cloud->frame = *frame;
    mesh->frame = *frame;
  }
  auto scans = std::make_shared<ScanSet>();
  if (scans_in) {
    if (!scans_in->cloud) throw Error("input 'scans': no cloud holding the scans' points");
    // Ray casting checks every point, so the scans are moved as they are, without the NaN policy's copy.
    if (cloud_is_scans) {
      scans->cloud = cloud;
    } else {
      auto moved = std::make_shared<PointCloud>(transform_cloud(*scans_in->cloud, t, ctx.threads()));
      if (frame) moved->frame = *frame;
      scans->cloud = std::move(moved);
    }
    scans->scans = scans_in->scans;
    for (auto& sc : scans->scans) sc.origin = t * sc.origin;
    scans->frame = frame ? *frame : scans_in->frame;
    scans->disagreement = scans_in->disagreement;
    scans->noise = scans_in->noise;
    scans->range_share = scans_in->range_share;
    ctx.metric("scans", static_cast<std::int64_t>(scans->scans.size()));
  }
  std::vector<double> m(16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = t.matrix()(r, c);
  ctx.metric("matrix", m);
  return {std::move(cloud), std::move(mesh), std::move(scans)};
}

void TransformNode::run(Context& ctx) {
  Moved m = move(ctx);
  ctx.output(kCloudOut, std::move(m.cloud));
  ctx.output(kMeshOut, std::move(m.mesh));
  ctx.output(kScansOut, std::move(m.scans));
}

// In a live run its inputs are the fuser's delta, the frame's new points: moved and passed on, so whatever
// follows the walk frame by frame sees them in this node's frame. Nothing is kept: a snapshot moves the
// upstream snapshot whole, which costs a copy of the map.
void TransformNode::add(Context& ctx) {
  Moved m = move(ctx);
  ctx.emit(kCloudOut, std::move(m.cloud));
  ctx.emit(kScansOut, std::move(m.scans));
}

void TransformNode::snapshot(Context& ctx, bool) { run(ctx); }

}  // namespace cellmap::filters
