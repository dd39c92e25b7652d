#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/robot.hpp"
#include "description.hpp"

namespace cellmap::robot::test {

// tests/data, found from CELLMAP_SOURCE_DIR or the working directory (the repo root in CTest).
std::filesystem::path shared_data();
std::filesystem::path robots_dir();  // .../robots/example-robot-data
std::filesystem::path ur5_urdf();
std::filesystem::path panda_urdf();
PackageLookup example_packages();

struct CellOptions {
  Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();  // where the robot's base stands
  double map_density = 10000;   // points/m² on the surfaces the headset sees
  double noise = 0.002;         // m, Gaussian per axis
  Eigen::Vector3d eye{2.2, -1.6, 1.7};  // the headset, looking at the robot
  bool occluder = true;         // a box between the headset and the robot hides part of it
  std::uint64_t seed = 7;
};

// A work cell as a headset maps it: floor, a table the robot stands on, boxes, and the robot. Only surfaces
// facing the headset and not behind the occluder are kept, so much of the robot is hidden.
struct Cell {
  PointCloud map;                 // frame "map"
  std::vector<char> is_robot;     // ground truth per map point
  Eigen::Isometry3d base_in_map;
};
Cell make_cell(const RobotModel& robot, const CellOptions& opt);

// Error of an estimated base_from_map against the true base pose: metres and degrees.
void pose_error(const Eigen::Isometry3d& base_from_map, const Eigen::Isometry3d& true_base_in_map, double& metres,
                double& degrees);

}  // namespace cellmap::robot::test
