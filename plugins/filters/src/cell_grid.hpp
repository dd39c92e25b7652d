#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::filters {

// A hashed grid of cubic cells: points sorted by cell (so a cell's points are contiguous and cache-friendly),
// and an open-addressing table from cell coordinates to the cell's range. Only occupied cells cost memory, so
// the extent of the cloud does not matter; a 64-bit linear cell index is checked, never allowed to wrap.
class CellGrid {
 public:
  CellGrid(const std::vector<Eigen::Vector3f>& points, double cell, int threads);

  double cell() const { return cell_; }
  std::size_t cells() const { return start_.size() - 1; }
  std::uint32_t begin(std::size_t c) const { return start_[c]; }
  std::uint32_t end(std::size_t c) const { return start_[c + 1]; }
  std::uint32_t count(std::size_t c) const { return start_[c + 1] - start_[c]; }
  // Points in cell order, and the input index of each.
  const kit::Scratch<Eigen::Vector3f>& sorted() const { return sorted_; }
  const kit::Scratch<std::uint32_t>& order() const { return order_; }

  using Coords = std::array<std::int64_t, 3>;
  Coords coords_of_cell(std::size_t c) const;
  Coords coords_of(const Eigen::Vector3f& p) const;
  // The cell at these coordinates, or -1 when it holds no point.
  std::int64_t find(const Coords& k) const;
  // Cells are numbered in the order of their linear key x + dim_x (y + dim_y z): the cells of one row (y, z) at
  // x-1, x, x+1 are consecutive, so a sweep in cell order can find them with pointers that only move forward.
  std::uint64_t key(std::size_t c) const { return cell_key_[c]; }
  std::uint64_t key_of(const Coords& k) const { return linear(k); }
  const std::array<std::uint64_t, 3>& dims() const { return dim_; }
  // The first cell whose key is at least `key` (cells() when none is).
  std::size_t lower_bound(std::uint64_t key) const;
  // World coordinate of the low corner of cell coordinate k along `axis`.
  double corner(int axis, std::int64_t k) const { return (static_cast<double>(lo_[axis] + k)) * cell_; }

 private:
  std::uint64_t linear(const Coords& k) const {
    return static_cast<std::uint64_t>(k[0]) + dim_[0] * (static_cast<std::uint64_t>(k[1]) + dim_[1] * static_cast<std::uint64_t>(k[2]));
  }
  double cell_, inv_;
  Coords lo_{};
  std::array<std::uint64_t, 3> dim_{};
  kit::Scratch<Eigen::Vector3f> sorted_;
  kit::Scratch<std::uint32_t> order_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint64_t> cell_key_;
  std::vector<std::uint64_t> slot_key_;
  std::vector<std::uint32_t> slot_cell_;
  int slot_shift_ = 0;
};

}  // namespace cellmap::filters
