#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry.hpp"

namespace cellmap::sim {

// A work cell as its YAML description says, everything in the cell frame (z up, floor top at z = 0).
struct CellDescription {
  std::string file;
  std::string name = "cell";
  std::vector<SceneObject> objects;
  bool has_robot = false;
  Eigen::Isometry3d cell_from_base = Eigen::Isometry3d::Identity();  // the robot's base frame in the cell frame
  std::string robot_where;  // "file:line:col" of the robot section, for messages about it
  // robot.stand: foot puts the underside of the base link and the links fixed below it (foot_point) at the position's height
  // (along the base's z), as a robot whose
  // base frame is not at its underside stands (origin, the default: the base frame's origin there).
  bool robot_on_foot = false;
  Aabb floor;               // the floor's top face extent, where a walker may go
};

// Parses a description; every error is one line "file:line:col: what". The file name is used for messages only.
CellDescription parse_cell(const std::string& yaml_text, const std::string& file_name);
CellDescription load_cell(const std::filesystem::path& file);

}  // namespace cellmap::sim
