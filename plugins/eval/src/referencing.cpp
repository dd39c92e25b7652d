#include "referencing.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::eval {

TransformError transform_error(const Eigen::Isometry3d& est, const Eigen::Isometry3d& truth) {
  TransformError e;
  e.translation_xyz_mm = (est.translation() - truth.translation()) * 1000.0;
  e.translation_mm = e.translation_xyz_mm.norm();
  const Eigen::Matrix3d d = truth.linear().transpose() * est.linear();
  e.rotation_deg = std::acos(std::clamp((d.trace() - 1.0) / 2.0, -1.0, 1.0)) * 180.0 / M_PI;
  return e;
}

Eigen::Isometry3d read_pose_yaml(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::BadFile&) {
    throw Error(file.string() + ": cannot open the pose file");
  } catch (const YAML::ParserException& e) {
    throw Error(file.string() + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  const YAML::Node m = root["matrix"];
  auto where = [&](const YAML::Node& n) {
    return file.string() + ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
  };
  if (!m) throw Error(file.string() + ": missing 'matrix' (4 rows of 4 numbers)");
  if (!m.IsSequence() || m.size() != 4) throw Error(where(m) + ": matrix: expected 4 rows of 4 numbers");
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r) {
    if (!m[r].IsSequence() || m[r].size() != 4) throw Error(where(m[r]) + ": matrix row " + std::to_string(r + 1) + ": expected 4 numbers");
    for (int c = 0; c < 4; ++c) {
      try {
        M(r, c) = m[r][c].as<double>();
      } catch (const YAML::Exception&) {
        throw Error(where(m[r][c]) + ": matrix: expected a number");
      }
    }
  }
  return checked_rigid(M, file.string() + ": matrix");
}

}  // namespace cellmap::eval
