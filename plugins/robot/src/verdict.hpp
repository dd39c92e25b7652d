#pragma once
#include <Eigen/Geometry>

#include <string>

#include "registration.hpp"

namespace cellmap::robot {

// The verdict on a finished fit: a quality gate it misses is res.failure (res.ok is its absence); a rival
// within min_margin, or no support found where a support is needed, makes it doubtful (res.doubt says why).
// `foot` is where the seed puts the base's underside in the map.
void judge_fit(RegistrationResult& res, const RegistrationOptions& opt, const Eigen::Vector3d& foot);

// What a support left out (res.support_left_out) was, in words: how far the robot's own points put it off the fit
// held on that surface, and in how many of that height's sigmas. The node's warning and the mesh's doubt say it.
std::string support_gap_clause(const RegistrationResult& res);

}  // namespace cellmap::robot
