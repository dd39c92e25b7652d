#pragma once
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "cellmap/types/robot.hpp"

namespace cellmap::serve {

using Triangle = std::array<Eigen::Vector3f, 3>;

// The robot's surface as triangles in its base frame: every link's shapes at the link's pose, primitives
// tessellated (a box's 12 triangles, a cylinder's and a sphere's 32 segments round), meshes as they are. More than
// max_triangles are brought under it by vertex clustering (decimate_triangles), so that a detailed visual mesh
// cannot slow the page; the demo's primitives are 1 500.
std::vector<Triangle> robot_triangles(const RobotModel& robot, std::size_t max_triangles);

// Vertex clustering: vertices merged on a grid (each cell's to their mean), triangles that lost a corner dropped,
// the cell grown until at most max_triangles are left. Keeps the outline of every part larger than a cell.
std::vector<Triangle> decimate_triangles(std::vector<Triangle> tris, std::size_t max_triangles);

}  // namespace cellmap::serve
