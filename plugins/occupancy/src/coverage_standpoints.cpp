#include "coverage_standpoints.hpp"

#include <cmath>

namespace cellmap::occupancy {
namespace {

constexpr int kBearings = 16;          // places per ring
constexpr double kRingStep = 0.5;      // m between rings
constexpr std::size_t kTargets = 200;  // a patch's cells tried per place, spread over the patch

// The column a body fills starts this far above the floor: the floor is the walk's eye less head_height, a few
// cm either way, and its own cells stand up to a cell above it; a person steps over less.
constexpr double kClearance = 0.3;

// Whether a person can stand with the eye at `eye`: no occupied or robot cell in the column from just above the
// floor up to the eye (a table, the robot).
bool standable(const CoverageGrid& g, const Eigen::Vector3d& eye, double floor) {
  for (double z = floor + kClearance; z <= eye.z(); z += g.leaf()) {
    int c[3];
    if (!g.cell_of({eye.x(), eye.y(), z}, c)) continue;
    const auto s = g.at(c[0], c[1], c[2]);
    if (s == CoverageGrid::kOccupied || s == CoverageGrid::kRobot) return false;
  }
  return true;
}

std::size_t seen_from(const CoverageGrid& g, const Eigen::Vector3d& eye, const std::vector<std::size_t>& targets,
                      const std::vector<std::uint8_t>& unseen, double walked) {
  std::size_t seen = 0;
  for (std::size_t t : targets) {
    bool clear = true;
    walk_segment(g, eye, g.centre(t), true, [&](std::size_t c) {
      const auto s = g.at(c);
      clear = s == CoverageGrid::kFree || unseen[c] ||
              (s == CoverageGrid::kUnknown && g.centre(c).squaredNorm() > walked * walked);
      return clear;
    });
    seen += clear;
  }
  return seen;
}

}  // namespace

std::vector<Standpoint> find_standpoints(const CoverageGrid& g, const std::vector<std::vector<std::size_t>>& patches,
                                         const std::vector<std::uint8_t>& unseen, const StandpointOptions& opt) {
  std::vector<Standpoint> out;
  for (std::size_t p = 0; p < patches.size() && int(p) < opt.patches; ++p) {
    const auto& cells = patches[p];
    if (cells.size() < std::size_t(opt.min_patch)) break;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (std::size_t c : cells) centre += g.centre(c);
    centre /= double(cells.size());
    std::vector<std::size_t> targets;
    const std::size_t step = (cells.size() + kTargets - 1) / kTargets;
    for (std::size_t i = 0; i < cells.size(); i += step) targets.push_back(cells[i]);
    Standpoint best;
    for (double ring = 0; ring <= opt.max_distance + 1e-9; ring += kRingStep)
      for (int b = 0; b < (ring > 0 ? kBearings : 1); ++b) {
        const double a = 2 * M_PI * b / kBearings;
        const Eigen::Vector3d eye(centre.x() + ring * std::cos(a), centre.y() + ring * std::sin(a), opt.eye);
        const double d = (centre - eye).norm();
        if (d < opt.min_distance || d > opt.max_distance || !standable(g, eye, opt.floor)) continue;
        const std::size_t seen = seen_from(g, eye, targets, unseen, opt.walked);
        if (seen <= best.seen_cells) continue;
        best = {eye, (centre - eye) / d, cells.size(), seen};
      }
    if (best.seen_cells > 0) out.push_back(best);
  }
  return out;
}

}  // namespace cellmap::occupancy
