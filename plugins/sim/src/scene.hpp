#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cell_description.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::sim {

// The whole cell as triangles (cell frame), with the solid each triangle came from so hidden contact faces
// can be told apart.
struct Scene {
  CellDescription cell;
  TriangleMesh mesh;                  // groups: one per object, plus "robot" last when a robot is placed
  std::vector<int> triangle_solid;    // index into solids, -1 for robot triangles
  std::vector<Solid> solids;          // every part of every object, in object order
  std::vector<int> solid_object;      // object index of each solid
  std::string base_frame = "robot_base";  // the robot's base frame (its model's); without a robot, this name
};

// `max_edge` bounds the triangle size of cylinders (boxes are flat and need no subdivision).
Scene build_scene(const CellDescription& cell, const RobotModel* robot, double max_edge = 0.02);

// The robot's shapes as triangles in its base frame.
TriangleMesh robot_triangles(const RobotModel& robot);

}  // namespace cellmap::sim
