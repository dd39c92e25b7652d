#include "cellmap/kit/pose_yaml.hpp"

#include <fmt/format.h>

#include <cmath>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::kit {

Eigen::Isometry3d pose_from_rpy(const std::vector<double>& xyz, const std::vector<double>& rpy) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(xyz.at(0), xyz.at(1), xyz.at(2));
  t.linear() = (Eigen::AngleAxisd(rpy.at(2), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.at(1), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.at(0), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d pose_from_quaternion(const std::vector<double>& xyz, const std::vector<double>& q,
                                       const std::string& what) {
  const Eigen::Quaterniond quat(q.at(3), q.at(0), q.at(1), q.at(2));
  const double n = quat.norm();
  if (!std::isfinite(n) || std::abs(n - 1.0) > 1e-3)
    throw Error(fmt::format("{}: quaternion ({}, {}, {}, {}) is not unit (norm {:.6g}): not a rotation", what,
                            q[0], q[1], q[2], q[3], n));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(xyz.at(0), xyz.at(1), xyz.at(2));
  t.linear() = quat.normalized().toRotationMatrix();
  return t;
}

namespace {

// [a, b, c] or {x:, y:, z:(, w:)}.
std::vector<double> values(const YamlReader& r, const YAML::Node& n, const std::string& field, std::size_t len) {
  std::vector<double> out;
  if (n.IsSequence()) {
    if (n.size() != len) r.fail(n, fmt::format("{}: expected {} values, got {}", field, len, n.size()));
    for (std::size_t i = 0; i < len; ++i) out.push_back(r.real(n[i], field));
    return out;
  }
  if (n.IsMap()) {
    static const char* keys[] = {"x", "y", "z", "w"};
    for (std::size_t i = 0; i < len; ++i) out.push_back(r.real(r.required(n, keys[i], field), field + "." + keys[i]));
    return out;
  }
  r.fail(n, field + ": expected a list or a map");
}

Eigen::Isometry3d matrix(const YamlReader& r, const YAML::Node& n) {
  if (!n.IsSequence()) r.fail(n, "matrix: expected 4 rows or 16 values");
  Eigen::Matrix4d m;
  if (n.size() == 16) {
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = r.real(n[i], "matrix");
  } else if (n.size() == 4) {
    for (int row = 0; row < 4; ++row) {
      const auto v = values(r, n[row], fmt::format("matrix row {}", row + 1), 4);
      for (int c = 0; c < 4; ++c) m(row, c) = v[c];
    }
  } else {
    r.fail(n, fmt::format("matrix: expected 4 rows or 16 values, got {}", n.size()));
  }
  return checked_rigid(m, r.where(n) + ": matrix");
}

}  // namespace

Eigen::Isometry3d read_pose(const YamlReader& r, const YAML::Node& node) {
  if (node.IsSequence()) return matrix(r, node);
  if (!node.IsMap()) r.fail(node, "expected a map with 'matrix' or 'position' + 'orientation'");
  if (node["matrix"]) return matrix(r, node["matrix"]);
  if (!node["position"]) r.fail(node, "neither 'matrix' nor 'position' is given");
  const auto xyz = values(r, node["position"], "position", 3);
  for (const char* key : {"orientation", "rotation", "quaternion"})
    if (node[key]) return pose_from_quaternion(xyz, values(r, node[key], key, 4), r.where(node[key]) + ": " + key);
  r.fail(node, "'position' is given without 'orientation'");
}

Eigen::Isometry3d read_pose_file(const std::filesystem::path& path) {
  const YamlReader r{path.string()};
  YAML::Node root = r.load();
  if (root.IsMap() && root["pose"]) root = root["pose"];
  return read_pose(r, root);
}

}  // namespace cellmap::kit
