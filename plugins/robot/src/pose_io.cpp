#include "pose_io.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::robot {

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
struct Reader {
  std::string file;

  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const {
    const auto m = n.Mark();
    if (m.line >= 0) throw Error(fmt::format("{}: line {}: {}", file, m.line + 1, msg));
    throw Error(fmt::format("{}: {}", file, msg));
  }
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field + ": expected a number");
    double v;
    if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v))
      fail(n, fmt::format("{}: '{}' is not a finite number", field, n.Scalar()));
    return v;
  }
  // [a, b, c] or {x:, y:, z:(, w:)}.
  std::vector<double> vec(const YAML::Node& n, const std::string& field, std::size_t len) const {
    std::vector<double> out;
    if (n.IsSequence()) {
      if (n.size() != len) fail(n, fmt::format("{}: expected {} values, got {}", field, len, n.size()));
      for (std::size_t i = 0; i < len; ++i) out.push_back(number(n[i], field));
      return out;
    }
    if (n.IsMap()) {
      static const char* keys[] = {"x", "y", "z", "w"};
      for (std::size_t i = 0; i < len; ++i) {
        if (!n[keys[i]]) fail(n, fmt::format("{}: missing '{}'", field, keys[i]));
        out.push_back(number(n[keys[i]], field + "." + keys[i]));
      }
      return out;
    }
    fail(n, field + ": expected a list or a map");
  }
  Eigen::Matrix4d matrix(const YAML::Node& n) const {
    if (!n.IsSequence()) fail(n, "matrix: expected 4 rows or 16 values");
    Eigen::Matrix4d m;
    if (n.size() == 16) {
      for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = number(n[i], "matrix");
    } else if (n.size() == 4) {
      for (int r = 0; r < 4; ++r) {
        const auto row = vec(n[r], fmt::format("matrix row {}", r + 1), 4);
        for (int c = 0; c < 4; ++c) m(r, c) = row[c];
      }
    } else {
      fail(n, fmt::format("matrix: expected 4 rows or 16 values, got {}", n.size()));
    }
    return m;
  }
};
}  // namespace

Eigen::Isometry3d read_pose_file(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw Error(path.string() + ": file not found");
  Reader r{path.string()};
  YAML::Node root;
  try {
    root = YAML::LoadFile(path.string());
  } catch (const YAML::Exception& e) {
    throw Error(fmt::format("{}: line {}: {}", r.file, e.mark.line + 1, e.msg));
  }
  if (root.IsMap() && root["pose"]) root = root["pose"];
  if (root.IsSequence()) return checked_rigid(r.matrix(root), r.file + ": matrix");
  if (!root.IsMap()) throw Error(r.file + ": expected a map with 'matrix' or 'position' + 'orientation'");
  if (root["matrix"]) return checked_rigid(r.matrix(root["matrix"]), r.file + ": matrix");
  if (!root["position"]) r.fail(root, "neither 'matrix' nor 'position' is given");
  const auto xyz = r.vec(root["position"], "position", 3);
  for (const char* key : {"orientation", "rotation", "quaternion"})
    if (root[key]) {
      const auto q = r.vec(root[key], key, 4);
      return pose_from_quaternion(xyz, q, fmt::format("{}: line {}: {}", r.file, root[key].Mark().line + 1, key));
    }
  r.fail(root, "'position' is given without 'orientation'");
}

}  // namespace cellmap::robot
