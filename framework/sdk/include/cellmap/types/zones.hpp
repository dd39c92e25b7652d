#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

// A named safety zone, as robot controllers define them (KUKA cell areas, UR safety planes).
struct Zone {
  enum class Kind { KeepOut, ReducedSpeed, AllowedContact, Monitoring };
  enum class Shape { Box, Cylinder, Sphere, Prism, HalfSpace };

  std::string name;
  Kind kind = Kind::KeepOut;
  Shape shape = Shape::Box;
  std::string frame;                                        // empty: the set's frame
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();   // shape frame in `frame`
  Eigen::Vector3d size = Eigen::Vector3d::Zero();           // box: x y z; cylinder: radius, height, 0; sphere: radius
  std::vector<Eigen::Vector2d> polygon;                     // prism: convex polygon in the shape frame's xy plane
  double z_min = 0.0, z_max = 0.0;                          // prism: height range along the shape frame's z
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();        // half-space: inside is normal . p <= offset
  double offset = 0.0;
  double speed_limit = 0.0;                                 // reduced-speed: m/s (0: unset)
  std::map<std::string, std::string> attributes;            // passed through to controllers
};

struct ZoneSet final : Data {
  CELLMAP_DATA_TYPE("zones")

  std::vector<Zone> zones;
  std::string frame;  // the robot's base frame, as the data that made it names it

  std::size_t bytes() const override;
  std::string summary() const override;
};

std::string_view to_string(Zone::Kind k);
std::string_view to_string(Zone::Shape s);

}  // namespace cellmap
