#pragma once
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <string>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/zones.hpp"
#include "scene.hpp"

namespace cellmap::sim {

// A dense laser-like cloud of the scene's surfaces, about one point per spacing^2, with normals, cell frame.
// Faces in contact with another solid (a box's bottom on the table, the floor under a leg) are left out: no
// scanner sees them.
PointCloud ground_truth_cloud(const Scene& scene, double spacing, std::uint64_t seed);

// Each object part as a zone named after its object (attributes: category, part), in the robot base frame.
ZoneSet object_zones(const Scene& scene);

void write_obj(const TriangleMesh& mesh, const std::filesystem::path& file, const std::string& header);
// Binary PCD (.pcd) or binary little-endian PLY (.ply), by extension; x y z and, when present, normals.
void write_cloud(const PointCloud& cloud, const std::filesystem::path& file, std::string format = {});
void write_pose_yaml(const Eigen::Isometry3d& world_from_base, const Eigen::Isometry3d& world_from_cell,
                     const std::string& base_frame,
                     const std::filesystem::path& file);
void write_objects_yaml(const Scene& scene, const std::filesystem::path& file);

}  // namespace cellmap::sim
