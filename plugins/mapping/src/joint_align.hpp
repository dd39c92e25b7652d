#pragma once
#include <Eigen/Geometry>
#include <limits>
#include <vector>

#include "cellmap/types/depth.hpp"
#include "depth_fusion.hpp"

namespace cellmap::mapping {

// Joint alignment of a walk's frames before they are fused: every frame gets a small correction (a turn about its
// own camera centre and a shift), all solved together so that each frame's points lie on its overlapping
// neighbours' surfaces, with a prior that holds each correction near zero at the device's own per-frame error, so
// that a frame keeps its device pose along whatever its overlaps leave unconstrained (a floor seen alone does not
// say where along itself a frame lies). The prior also fixes the gauge: moving every frame together changes no
// overlap, so the prior alone decides it, and it puts the corrections' common part near zero.
struct JointAlignOptions {
  std::size_t points = 500;         // sampled per frame for the point-to-plane terms
  std::size_t neighbours = 6;       // overlapping frames each frame is compared with (the most overlapping ones)
  double sigma_translation = 0.002; // m, per axis: the device's per-frame position error
  double sigma_rotation_deg = 0.1;  // degrees, per axis: its per-frame orientation error
  // 0: every frame is aligned; else at most this many, spread evenly over the walk (the first and the last among
  // them). The field is the walk's, so it holds for every frame; a frame not aligned keeps its device pose, since
  // its error is its own and its neighbours' corrections do not tell it.
  std::size_t frames = 0;
  // When a bias of the range alone explains more than this share of the frames' disagreement (the test below), the
  // alignment takes the solution with its table instead: the field over the image cannot hold such a bias, and
  // takes a wrong share of it into the frames' poses. 1: never by its share (the test is still made).
  double table_share = 1;
  // ... or when its solution would put the map farther than this from the alignment's own (m, RMS over the aligned
  // frames' points; JointAlignResult::table_moves): then the choice matters more than the share says. A range
  // scale error on a walk that sees the robot from one side: the two explain the frames about as well, and place
  // the map 5.4-9.7 mm apart on the corpus's wall cells at 0.7% (the walls without a scale error: 0.4-4.5 mm).
  // Infinite: never.
  double table_moves = std::numeric_limits<double>::infinity();
  // ... and only where the walk tells the table from the field over the image: their largest canonical
  // correlation below this (JointAlignResult::table_correlation; the corpus walks 0.70-0.92, a circle of frames at
  // one distance, where the table made the map worse, 0.96).
  double table_correlation = 0.93;
};

struct JointAlignResult {
  std::vector<Eigen::Isometry3d> poses;  // adjusted camera_to_world, one per frame
  std::vector<double> translation;       // per frame: metres the camera centre moved (0: not aligned)
  std::vector<double> angle;             // per frame: degrees it turned
  std::size_t links = 0;                 // (frame, neighbour) pairs compared
  std::size_t aligned = 0;               // frames aligned (JointAlignOptions::frames); the others keep their pose
  std::size_t unlinked = 0;              // aligned frames no neighbour overlaps: they keep their device pose
  std::size_t terms = 0;                 // point-to-plane terms in the last solve
  // The frames' disagreement: the robust spread (1.4826 x median absolute) of the point-to-plane distances between
  // neighbouring frames, found at the device poses and again at the adjusted ones (with a range table taken, with
  // it taken off too).
  double residual_before = 0, residual_after = 0;
  // The same spread of every aligned frame's points about its own surface: what the frames' noise alone leaves.
  double residual_self = 0;
  // The test of a bias of the range alone, which a field over the image cannot hold: the spread between frames
  // once the alignment's last terms are solved again with a table of the range let free as well, and the spread of
  // the same terms, to first order, at the alignment's solution (the two are read against each other).
  // Both -1 when more than 200 frames were aligned (not measured).
  double residual_after_table = -1, residual_linear = -1;
  // The share of the disagreement beyond the noise (as a variance) that the table explains; -1: not measured.
  double range_share = -1;
  // With the table taken, residual_after as the alignment left it, before the table; else -1.
  double residual_before_table = -1;
  // How well the walk told the table from the field over the image (1: not at all; -1: not measured). At or above
  // table_correlation the table is not taken, whatever its share: the walk cannot say which of the two it is.
  double table_correlation = -1;
  // How far the solution with the table would move the aligned frames' points (m, RMS; -1: not measured).
  double table_moves = -1;
  // The table, when its share was above table_share or its move above table_moves, and its correlation below
  // table_correlation, and the poses and the field are its solution's; else empty.
  RangeTable range_table;
  // The range bias the frames still showed, estimated with the poses: per pixel, m too long along its ray (empty
  // rays: 0), to be taken off with the fusion's own; and its value at the image centre.
  std::vector<float> range_bias;
  double range_bias_centre = 0;
};

// A spread between frames with their own noise `self` taken out, √(spread² − self²) (m): what they disagree
// about beyond it.
double beyond_noise(double spread, double self);

// Loads every frame of `seq` (with fusion's cut-offs and range bias) and aligns them. Throws Error naming the frame
// when a frame cannot be loaded.
JointAlignResult joint_align(const DepthSequence& seq, const FusionOptions& fusion, const JointAlignOptions& options,
                             int threads);

}  // namespace cellmap::mapping
