#pragma once
#include <Eigen/Geometry>
#include <string>

#include "cellmap/error.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::robot {

// The map -> base direction of a transform that links `map_frame` with the robot base, whichever way it was
// published: p_target = transform * p_source, so source == map is already map -> base.
inline Eigen::Isometry3d base_from_map(const RigidTransform& t, const std::string& map_frame,
                                       const std::string& port) {
  if (t.source_frame == map_frame && t.target_frame != map_frame) return t.transform;
  if (t.target_frame == map_frame) return t.transform.inverse();
  throw Error("input '" + port + "' links '" + t.source_frame + "' to '" + t.target_frame +
              "', neither of which is the map cloud's frame '" + map_frame + "'");
}

}  // namespace cellmap::robot
