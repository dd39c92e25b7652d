#pragma once
// The dense grid occupancy.coverage measures on: a box about the robot's base holding its reach and the places a
// person stands to look into it, each cell unknown, free, occupied or the robot's own. A dense array, not an
// OcTree: the box is small (1.4M cells at 10 cm for a 1.3 m reach) and a ray step is then one index update.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace cellmap::occupancy {

class CoverageGrid {
 public:
  enum State : std::uint8_t { kUnknown, kFree, kOccupied, kRobot };

  // Cells of `leaf` over [lo, hi] (grown to whole cells).
  CoverageGrid(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double leaf);

  double leaf() const { return leaf_; }
  const Eigen::Vector3d& lo() const { return lo_; }
  const int* dims() const { return n_; }
  std::size_t size() const { return state_.size(); }

  // The cell holding p, false outside the box.
  bool cell_of(const Eigen::Vector3d& p, int c[3]) const {
    for (int k = 0; k < 3; ++k) {
      const double f = (p[k] - lo_[k]) * inv_leaf_;
      if (!(f >= 0) || f >= n_[k]) return false;
      c[k] = static_cast<int>(f);
    }
    return true;
  }
  bool inside(int x, int y, int z) const { return x >= 0 && y >= 0 && z >= 0 && x < n_[0] && y < n_[1] && z < n_[2]; }
  std::size_t index(int x, int y, int z) const {
    return (std::size_t(z) * std::size_t(n_[1]) + std::size_t(y)) * std::size_t(n_[0]) + std::size_t(x);
  }
  void coords(std::size_t i, int c[3]) const {
    c[0] = int(i % std::size_t(n_[0]));
    c[1] = int(i / std::size_t(n_[0]) % std::size_t(n_[1]));
    c[2] = int(i / (std::size_t(n_[0]) * std::size_t(n_[1])));
  }
  Eigen::Vector3d centre(std::size_t i) const {
    int c[3];
    coords(i, c);
    return centre(c[0], c[1], c[2]);
  }
  Eigen::Vector3d centre(int x, int y, int z) const {
    return lo_ + leaf_ * Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5);
  }
  // Outside the box: unknown.
  State at(int x, int y, int z) const { return inside(x, y, z) ? State(state_[index(x, y, z)]) : kUnknown; }
  State at(std::size_t i) const { return State(state_[i]); }
  void set(std::size_t i, State s) { state_[i] = s; }

 private:
  Eigen::Vector3d lo_;
  double leaf_, inv_leaf_;
  int n_[3];
  std::vector<std::uint8_t> state_;
};

// The cells a segment crosses inside the grid's box, in order from `from` to `to` (Amanatides and Woo's walk),
// each given to visit(index); the cell holding `to` is left out when `skip_last`. A segment wholly outside the
// box visits nothing. visit returns false to stop the walk.
template <class Visit>
void walk_segment(const CoverageGrid& g, const Eigen::Vector3d& from, const Eigen::Vector3d& to, bool skip_last,
                  Visit&& visit);

}  // namespace cellmap::occupancy

#include "coverage_walk.inl"
