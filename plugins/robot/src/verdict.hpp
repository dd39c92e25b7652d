#pragma once
#include <Eigen/Geometry>

#include "registration.hpp"

namespace cellmap::robot {

// The verdict on a finished fit: a quality gate it misses is res.failure (res.ok is its absence); a rival
// within min_margin, or no support found where a support is needed, makes it doubtful (res.doubt says why).
// `foot` is where the seed puts the base's underside in the map.
void judge_fit(RegistrationResult& res, const RegistrationOptions& opt, const Eigen::Vector3d& foot);

}  // namespace cellmap::robot
