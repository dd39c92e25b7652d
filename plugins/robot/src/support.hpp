#pragma once
#include <Eigen/Geometry>
#include <vector>

namespace cellmap::robot {

// The surface the robot stands on (a table top, a stand, the floor; a ceiling's plate it hangs from, a wall it is
// mounted on) under the seed's base: n·p = offset in the map, n pointing from the surface to the robot. On a
// spatial mesh this is what the map can vouch for best: a large flat patch, many triangles, while the robot itself
// is a few coarse ones.
struct SupportPlane {
  bool found = false;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double offset = 0;
  double rms = 0;          // m, of the plane's inliers
  std::size_t points = 0;  // inliers
  std::size_t cells = 0;   // distinct correlation cells the inliers fall in (for its uncertainty)
};

struct SupportOptions {
  double search_height = 0.05;  // m: the plane is looked for this far along the mount's axis from the seed's foot
  double radius = 0.6;          // m: across that axis around the seed's foot
  double max_tilt = 0.17;       // rad: planes turned more than this from square to the axis are not a support
  std::size_t min_points = 200;
  double cell = 0.05;           // m: correlation cell
};

// The axes the robot may be mounted along, from the surface to the base, in the map, in the order to try them:
// gravity's up or down for a seed within 45 degrees of it (the map is gravity-aligned, and a seed's tilt is mostly
// the user's hand), then, for a seed tilted more than a support may be (`max_tilt`), its own z (a tilted mount);
// for a seed farther off gravity, its own z alone (a wall).
std::vector<Eigen::Vector3d> mount_axes(const Eigen::Isometry3d& seed, double max_tilt);

// `foot` is where the seed puts the base's underside, in the map; `turn` turns the map into the frame the plane is
// looked for in, whose z is the mount's axis (identity for a robot standing upright).
SupportPlane find_support(const std::vector<Eigen::Vector3f>& crop, const Eigen::Vector3d& foot,
                          const Eigen::Matrix3d& turn, const SupportOptions& opt);

// Number of distinct cubic cells of side `cell` the points fall in: residuals of one cell share the map's
// local error (a mesh triangle, one frame's pose), so they are one observation, not many.
std::size_t distinct_cells(const std::vector<Eigen::Vector3d>& pts, double cell);

}  // namespace cellmap::robot
