#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/robot.hpp"

namespace cellmap::robot {

// What the map says of the joint values the model was posed at. The fit moves the robot as one rigid body: when a
// joint value is not the robot's (rounded, read off the pendant in another convention, the arm moved after it was
// read), the links beyond it stand turned off the map and the base takes part of the turn, a fit that looks right
// and is not. So the fit is linearised once more with every movable joint free beside the base's six unknowns
// (point to plane, on each link's own surface samples that have a map point near), and each joint's value read.
struct JointOffset {
  std::string joint;         // a key of RobotModel::joints
  bool prismatic = false;
  double offset = 0;         // rad (m: prismatic): the value the map shows less the value given
  double sigma = 0;          // its 1 sigma, the map's error correlated over correlation_cell
  std::size_t pairs = 0;     // samples of the links it moves that have a map point near
};

struct JointFitOptions {
  double max_distance = 0.015;     // m: sample-to-map bound
  double loss_scale = 0.003;       // m: Huber threshold
  double density = 20000;          // samples/m² of each link's surface
  std::size_t max_samples = 20000;  // samples near the map kept (evenly strided beyond this: a large robot's 5 m²)
  double correlation_cell = 0.05;  // m: pairs within one cell of this side count as one observation in sigma
  std::size_t min_pairs = 300;     // a joint whose links hold fewer is not read
  // The base's tilt and height stay the fit's (the surface it stands on held them): a shoulder's turn and the
  // base's tilt look alike on a robot seen from one side.
  bool hold_tilt = false;
};

// The joints that move a link holding at least min_pairs pairs, in RobotModel::joints order. `base_from_map` is the
// fit. Each link's samples are its surface (RobotLink::surface, else its shapes).
std::vector<JointOffset> joint_offsets(const RobotModel& model, const PointCloud& map,
                                       const Eigen::Isometry3d& base_from_map, const JointFitOptions& opt);

}  // namespace cellmap::robot
