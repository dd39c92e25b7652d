#include "transform.hpp"

#include <cmath>

#include <fmt/format.h>

namespace cellmap::filters {

Eigen::Isometry3d preset_transform(const std::string& preset) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d r;
  if (preset == "y_up_to_z_up") {
    r << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    t.linear() = r;
  } else if (preset == "z_up_to_y_up") {
    r << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    t.linear() = r;
  } else if (preset != "none") {
    throw Error(fmt::format("unknown frame preset '{}'", preset));
  }
  return t;
}

Eigen::Matrix3d rotation_rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

PointCloud transform_cloud(const PointCloud& in, const Eigen::Isometry3d& t) {
  PointCloud out = in;
  const Eigen::Matrix3d r = t.linear();
  for (auto& p : out.points) p = (t * p.cast<double>()).cast<float>();
  for (auto& n : out.normals) n = (r * n.cast<double>()).cast<float>();
  return out;
}

TriangleMesh transform_mesh(const TriangleMesh& in, const Eigen::Isometry3d& t) {
  TriangleMesh out = in;
  const Eigen::Matrix3d r = t.linear();
  for (auto& p : out.vertices) p = (t * p.cast<double>()).cast<float>();
  for (auto& n : out.vertex_normals) n = (r * n.cast<double>()).cast<float>();
  return out;
}

NodeSpec TransformNode::spec() {
  return NodeSpec("filter.transform", "Rigid transform of a cloud and/or a mesh, with frame presets")
      .describe("Applies p' = T_input * T_given * T_preset * p: first the preset (y_up_to_z_up turns HoloLens "
                "world coordinates, right-handed y-up with -z forward, into the z-up cell frame: (x, y, z) -> "
                "(x, -z, y)), then the given transform (translation with rpy or quaternion, or a 4x4 matrix), "
                "then the transform wired into the optional 'transform' input. Wire a cloud, a mesh, scans or "
                "any of them together; an output whose input is not wired is published empty. Scans whose points "
                "are the wired cloud (the depth fuser's two outputs) share the transformed cloud instead of a "
                "second copy.")
      .optional_input<PointCloud>("cloud", "points to transform")
      .optional_input<TriangleMesh>("mesh", "mesh to transform (e.g. a HoloLens spatial-mapping mesh)")
      .optional_input<ScanSet>("scans", "scans with their sensor origins (mapping.depth_fuser), for ray casting")
      .optional_input<RigidTransform>("transform", "applied last, e.g. a registration result")
      .output<PointCloud>("cloud", "transformed points (empty when no cloud is wired)")
      .output<TriangleMesh>("mesh", "transformed mesh (empty when no mesh is wired)")
      .output<ScanSet>("scans", "transformed scans and origins (empty when no scans are wired)")
      .param(ParamSpec::choice("preset", "none", {"none", "y_up_to_z_up", "z_up_to_y_up"})
                 .describe("frame change applied first"))
      .param(ParamSpec::vector("translation", {0, 0, 0}, 3).with_unit("m").describe("translation of the given transform"))
      .param(ParamSpec::vector("rpy", {0, 0, 0}, 3).with_unit("rad").describe(
          "roll, pitch, yaw of the given transform, R = Rz(yaw) Ry(pitch) Rx(roll); not with quaternion"))
      .param(ParamSpec::vector("quaternion", {0, 0, 0, 1}, 4).describe(
          "rotation of the given transform as [x, y, z, w] (normalised); not with rpy"))
      .param(ParamSpec::vector("matrix", {}, 16).make_optional().describe(
          "the given transform as a row-major 4x4 (translation in m); not with translation, rpy or quaternion"))
      .param(ParamSpec::string("frame", "").describe("frame name of the outputs; empty keeps the input's"))
      .param(nan_param());
}

TransformNode::TransformNode(const Params& p) {
  const Eigen::Isometry3d preset = preset_transform(p.get<std::string>("preset"));
  Eigen::Isometry3d given = Eigen::Isometry3d::Identity();
  if (p.has("matrix")) {
    for (const char* other : {"translation", "rpy", "quaternion"})
      if (p.has(other)) throw ParamError(other, fmt::format("{} cannot be set together with matrix", other));
    const auto v = p.get<std::vector<double>>("matrix");
    if (v.size() != 16) throw ParamError("matrix", fmt::format("matrix needs 16 values, got {}", v.size()));
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = v[4 * r + c];
    try {
      given = checked_rigid(m, "matrix");
    } catch (const Error& e) {
      throw ParamError("matrix", e.what());
    }
  } else {
    if (p.has("rpy") && p.has("quaternion")) throw ParamError("quaternion", "set rpy or quaternion, not both");
    const auto t = p.get<std::vector<double>>("translation");
    given.translation() = Eigen::Vector3d(t.at(0), t.at(1), t.at(2));
    if (p.has("quaternion")) {
      const auto q = p.get<std::vector<double>>("quaternion");
      Eigen::Quaterniond qq(q.at(3), q.at(0), q.at(1), q.at(2));
      if (!(qq.norm() > 1e-9)) throw ParamError("quaternion", "quaternion has zero length");
      given.linear() = qq.normalized().toRotationMatrix();
    } else {
      const auto r = p.get<std::vector<double>>("rpy");
      given.linear() = rotation_rpy(r.at(0), r.at(1), r.at(2));
    }
  }
  transform_ = given * preset;
  const auto frame = p.get<std::string>("frame");
  if (!frame.empty()) frame_ = frame;
  nan_ = read_nan(p);
}

void TransformNode::run(Context& ctx) {
  auto cloud_in = ctx.input<PointCloud>("cloud");
  auto mesh_in = ctx.input<TriangleMesh>("mesh");
  auto scans_in = ctx.input<ScanSet>("scans");
  if (!cloud_in && !mesh_in && !scans_in) throw Error("filter.transform: wire a 'cloud', a 'mesh' or a 'scans' input");
  Eigen::Isometry3d t = transform_;
  if (auto tin = ctx.input<RigidTransform>("transform")) t = tin->transform * t;
  auto cloud = std::make_shared<PointCloud>();
  bool cloud_is_scans = false;  // the transformed cloud is also the scans' points
  if (cloud_in) {
    std::size_t dropped = 0;
    auto in = usable_cloud(cloud_in, "cloud", nan_, &dropped);
    cloud_is_scans = scans_in && scans_in->cloud.get() == cloud_in.get() && dropped == 0;
    *cloud = transform_cloud(*in, t);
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
  if (frame_) {
    cloud->frame = *frame_;
    mesh->frame = *frame_;
  }
  auto scans = std::make_shared<ScanSet>();
  if (scans_in) {
    if (!scans_in->cloud) throw Error("input 'scans': no cloud holding the scans' points");
    // Ray casting checks every point, so the scans are moved as they are, without the NaN policy's copy.
    if (cloud_is_scans) {
      scans->cloud = cloud;
    } else {
      auto moved = std::make_shared<PointCloud>(transform_cloud(*scans_in->cloud, t));
      if (frame_) moved->frame = *frame_;
      scans->cloud = std::move(moved);
    }
    scans->scans = scans_in->scans;
    for (auto& sc : scans->scans) sc.origin = t * sc.origin;
    scans->frame = frame_ ? *frame_ : scans_in->frame;
    ctx.metric("scans", static_cast<std::int64_t>(scans->scans.size()));
  }
  std::vector<double> m(16);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[4 * r + c] = t.matrix()(r, c);
  ctx.metric("matrix", m);
  ctx.output("cloud", std::move(cloud));
  ctx.output("mesh", std::move(mesh));
  ctx.output("scans", std::move(scans));
}

}  // namespace cellmap::filters
