#pragma once
// The dense grid occupancy.coverage measures on: a box about the robot's base holding its reach and the places a
// person stands to look into it, each cell unknown, free, occupied or the robot's own. A dense array, not an
// OcTree: the box is small (1.4M cells at 10 cm for a 1.3 m reach) and a ray step is then one index update.
#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "cellmap/kit/grid_walk.hpp"

namespace cellmap::occupancy {

class CoverageGrid {
 public:
  enum State : std::uint8_t { kUnknown, kFree, kOccupied, kRobot };

  // Cells of `leaf` over [lo, hi] (grown to whole cells).
  CoverageGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf);

  const kit::BoxGrid& box() const { return box_; }
  double leaf() const { return box_.leaf; }
  const Eigen::Vector3d& lo() const { return box_.lo; }
  const int* dims() const { return box_.n; }
  std::size_t size() const { return state_.size(); }

  // The cell holding p, false outside the box.
  bool cell_of(const Eigen::Vector3d& p, int c[3]) const { return box_.cell_of(p, c); }
  bool inside(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < box_.n[0] && y < box_.n[1] && z < box_.n[2]; }
  std::size_t index(int x, int y, int z) const { return box_.index(x, y, z); }
  void coords(std::size_t i, int c[3]) const {
    c[0] = int(i % std::size_t(box_.n[0]));
    c[1] = int(i / std::size_t(box_.n[0]) % std::size_t(box_.n[1]));
    c[2] = int(i / (std::size_t(box_.n[0]) * std::size_t(box_.n[1])));
  }
  Eigen::Vector3d centre(std::size_t i) const {
    int c[3];
    coords(i, c);
    return centre(c[0], c[1], c[2]);
  }
  Eigen::Vector3d centre(int x, int y, int z) const {
    return box_.lo + box_.leaf * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
  }
  // Outside the box: unknown.
  State at(int x, int y, int z) const { return inside(x, y, z) ? State(state_[index(x, y, z)]) : kUnknown; }
  State at(std::size_t i) const { return State(state_[i]); }
  void set(std::size_t i, State s) { state_[i] = s; }

 private:
  kit::BoxGrid box_;
  std::vector<std::uint8_t> state_;
};

// The cells a segment crosses inside the grid's box (kit::walk_segment), each given to visit(index).
template <class Visit>
void walk_segment(const CoverageGrid& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to, bool skip_last,
                  Visit&& visit) {
  kit::walk_segment(g.box(), from, to, skip_last, std::forward<Visit>(visit));
}

}  // namespace cellmap::occupancy

