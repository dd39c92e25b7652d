#pragma once
// The zone file: named safety zones in YAML, validated against a fixed schema with located errors.
#include <optional>
#include <string>

#include "cellmap/types/zones.hpp"

namespace cellmap::zones {

// Schema (per zone: name, kind, shape and the shape's fields are required; the rest optional):
//   frame: panda_link0               # the robot's base frame; optional, then it is the robot's base
//   zones:
//     - name: fence                    # [A-Za-z0-9_.-]+, unique
//       kind: keep_out                 # keep_out | reduced_speed | allowed_contact | monitoring
//       shape: box                     # box | cylinder | sphere | prism | half_space
//       frame: panda_link0             # optional, must be the file's frame when given
//       position: [x, y, z]            # optional, m
//       orientation: [qx, qy, qz, qw]  # optional unit quaternion; or rpy: [roll, pitch, yaw] in rad
//       size: [x, y, z]                # box, m, > 0
//       radius: r                      # cylinder, sphere, m, > 0
//       height: h                      # cylinder (centred on the pose, along z), m, > 0
//       polygon: [[x, y], ...]         # prism: >= 3 vertices, strictly convex, in the pose's xy plane
//       z_min: a                       # prism: height range along the pose's z, z_min < z_max
//       z_max: b
//       normal: [x, y, z]              # half_space: inside is normal . p <= offset (normalised on read)
//       offset: d
//       speed_limit: v                 # reduced_speed only, required there, m/s > 0
//       attributes: {key: value}       # passed through to controllers
//       aabb: {min: [..], max: [..]}   # written in controller files; ignored on read
// Errors: `file:line:col: zone 'name': message`. robot_base: the robot's base frame, when known: a file naming
// another frame is refused, one naming none is in it (without robot_base, a file must name its frame).
ZoneSet read_zones(const std::string& path, const std::optional<std::string>& robot_base = std::nullopt);
ZoneSet parse_zones(const std::string& text, const std::string& file_name,
                    const std::optional<std::string>& robot_base = std::nullopt);

// Numbers in shortest round-trip form, so reading the text back gives the same zones.
// with_aabb: add each bounded zone's axis-aligned box in the set's frame (for controller integrations).
std::string zones_to_yaml(const ZoneSet& set, bool with_aabb = false);

// Axis-aligned bounds of a bounded zone in its frame; false for a half-space.
bool zone_bounds(const Zone& z, Eigen::Vector3d& lo, Eigen::Vector3d& hi);

}  // namespace cellmap::zones
