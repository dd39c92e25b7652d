#pragma once
// MoveIt's planning-scene text format (.scene), as PlanningScene::saveGeometryToStream writes it in MoveIt 1
// noetic and loadGeometryFromStream reads it:
//   <scene name>
//   * <object id>
//   <object position x y z>
//   <object orientation qx qy qz qw>
//   <shape count>
//   per shape: box | cylinder | sphere | mesh line, its dimensions (mesh: "V T", V vertex lines, T
//   triangle lines), the shape pose (2 lines, relative to the object), the colour "r g b a"
//   <subframe count> (0 here)
//   .
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "cellmap/types/zones.hpp"

namespace cellmap::zones {

struct SceneShape {
  std::string type;  // box, cylinder, sphere, mesh
  std::vector<double> dims;  // box: x y z; cylinder: radius length; sphere: radius
  std::vector<Eigen::Vector3d> vertices;  // mesh
  std::vector<std::array<unsigned, 3>> triangles;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::array<float, 4> color{0, 0, 0, 0};
};

struct SceneObject {
  std::string id;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  std::vector<SceneShape> shapes;
};

struct Scene {
  std::string name;
  std::vector<SceneObject> objects;
};

struct ExportOptions {
  double half_space_size = 10.0;      // m, side of the box standing for a half-space
  double half_space_thickness = 0.1;  // m, how far the box reaches into the half-space
};

// Keep-out zones as collision objects: box, cylinder and sphere as themselves, a prism as a closed mesh
// (outward triangles), a half-space as a large thin box whose top face lies on the plane.
Scene scene_from_zones(const ZoneSet& zones, const std::string& name, const ExportOptions& opt);
std::string scene_to_text(const Scene& scene);
// Errors: `file:line: message`.
Scene parse_scene(const std::string& text, const std::string& file_name);

}  // namespace cellmap::zones
