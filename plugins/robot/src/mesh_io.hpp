#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <memory>

#include "cellmap/types/mesh.hpp"

namespace cellmap::robot {

// Loads every triangle of an STL (binary or ASCII), COLLADA or OBJ file with assimp, node transforms applied
// and `scale` multiplied in per axis. COLLADA's up-axis rotation is not applied: URDF meshes are authored in the
// link frame, as ROS loads them. Throws Error naming the file when it cannot be read or holds no triangle.
std::shared_ptr<TriangleMesh> load_mesh(const std::filesystem::path& path, const Eigen::Vector3d& scale);

}  // namespace cellmap::robot
