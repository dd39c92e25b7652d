#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/types/zones.hpp"

namespace cellmap::eval {

// Ground-truth occupancy of one object: solids (boxes centred at pose with full extents; cylinders along local z).
struct GtSolid {
  bool cylinder = false;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: x y z; cylinder: radius, height, 0
};
struct GtObject {
  std::string name, category;
  std::vector<GtSolid> solids;
};

bool inside(const GtSolid& s, const Eigen::Vector3d& p);
// 0 inside.
double distance(const GtSolid& s, const Eigen::Vector3d& p);
void bounds(const GtSolid& s, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

// The objects YAML sim.cell writes (frame, objects: name, category, parts: shape, center, quaternion_xyzw, size |
// radius + height). Errors are "file:line:col: what".
std::vector<GtObject> read_objects_yaml(const std::filesystem::path& file, std::string* frame = nullptr);
// Zones grouped by name into objects (attribute "category" kept); only box and cylinder zones are solids.
std::vector<GtObject> objects_from_zones(const ZoneSet& zones);

}  // namespace cellmap::eval
