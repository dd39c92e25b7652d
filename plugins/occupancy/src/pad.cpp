#include "pad.hpp"

#include <array>
#include <string>

#include "cellmap/error.hpp"
#include "key_table.hpp"
#include "tree_ops.hpp"

namespace cellmap::occupancy {
namespace {

using Cell = std::array<int, 3>;  // signed grid index at one level: key - 32768, scaled

PackedKey pack_cell(const Cell& c) {
  constexpr std::uint64_t off = 1u << 20;
  return std::uint64_t(c[0] + off) | (std::uint64_t(c[1] + off) << 21) | (std::uint64_t(c[2] + off) << 42);
}

Cell shift_down(const Cell& c, int by) { return {c[0] >> by, c[1] >> by, c[2] >> by}; }  // floor division

struct LevelSet {
  KeyTable table{1 << 12};
  std::vector<Cell> cells;
  void add(const Cell& c) {
    if (table.insert(pack_cell(c))) cells.push_back(c);
  }
};

// Min-corner key of a leaf at `depth` (the iterator's key points somewhere inside a coarse node).
octomap::OcTreeKey min_corner(const octomap::OcTreeKey& k, unsigned depth, unsigned tree_depth) {
  const unsigned mask = ~((1u << (tree_depth - depth)) - 1u);
  return octomap::OcTreeKey(k[0] & mask, k[1] & mask, k[2] & mask);
}

octomap::OcTreeKey to_out_key(const Cell& c, int shift) {
  octomap::OcTreeKey k;
  for (int i = 0; i < 3; ++i) {
    // A product, not a shift: shifting a negative cell index left is undefined before C++20 (UBSan).
    long v = long(c[i]) * (1L << shift) + 32768;
    if (v < 0 || v > 65535)
      throw Error("occupancy.pad: the padded map leaves OctoMap's key range; use fewer levels or a smaller map");
    k[i] = octomap::key_type(v);
  }
  return k;
}

}  // namespace

std::unique_ptr<octomap::OcTree> pad(const octomap::OcTree& in, int levels, PadStats* stats) {
  if (levels < 0) throw Error("occupancy.pad: levels must be >= 0");
  const unsigned D = in.getTreeDepth();
  const double res_out = in.getResolution() / double(1 << levels);
  auto out = make_tree_like(in, res_out);
  if (stats) stats->added.assign(levels, 0);

  // Level 0: every occupied cell at the input resolution.
  std::vector<LevelSet> sets(levels + 1);
  for (auto it = in.begin_leafs(), end = in.end_leafs(); it != end; ++it) {
    if (!in.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    const octomap::OcTreeKey k0 = min_corner(it.getKey(), depth, D);
    const int n = 1 << (D - depth);
    for (int x = 0; x < n; ++x)
      for (int y = 0; y < n; ++y)
        for (int z = 0; z < n; ++z)
          sets[0].add({int(k0[0]) - 32768 + x, int(k0[1]) - 32768 + y, int(k0[2]) - 32768 + z});
  }

  for (int level = 1; level <= levels; ++level) {
    auto covered = [&](const Cell& c) {  // c at level - 1
      for (int j = 0; j < level; ++j)
        if (sets[j].table.contains(pack_cell(shift_down(c, level - 1 - j)))) return true;
      return false;
    };
    // Cells outside the padded region only border its outermost layer, so only that layer is scanned.
    const std::vector<Cell> boundary = sets[level - 1].cells;
    LevelSet& shell = sets[level];
    for (const Cell& b : boundary) {
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            if (!dx && !dy && !dz) continue;
            const Cell nb{b[0] + dx, b[1] + dy, b[2] + dz};
            if (covered(nb)) continue;
            // The half-size children of the neighbour that touch b: on an axis where the neighbour lies
            // ahead only its near half, behind only its far half, level with b both.
            const int d[3] = {dx, dy, dz};
            int lo[3], hi[3];
            for (int i = 0; i < 3; ++i) {
              lo[i] = d[i] == -1 ? 1 : 0;
              hi[i] = d[i] == 1 ? 0 : 1;
            }
            for (int ex = lo[0]; ex <= hi[0]; ++ex)
              for (int ey = lo[1]; ey <= hi[1]; ++ey)
                for (int ez = lo[2]; ez <= hi[2]; ++ez)
                  shell.add({2 * nb[0] + ex, 2 * nb[1] + ey, 2 * nb[2] + ez});
          }
    }
    if (stats) stats->added[level - 1] = shell.cells.size();
  }

  // Free leaves first (padding may cover some), then the input's occupied leaves as coarse nodes, then the
  // shells at their own sizes.
  for (auto it = in.begin_leafs(), end = in.end_leafs(); it != end; ++it) {
    if (in.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    if (int(depth) < levels)
      throw Error("occupancy.pad: a free node of " + std::to_string(it.getSize()) + " m cannot be refined " +
                  std::to_string(levels) + " levels");
    const octomap::OcTreeKey k0 = min_corner(it.getKey(), depth, D);
    set_node(*out, to_out_key({int(k0[0]) - 32768, int(k0[1]) - 32768, int(k0[2]) - 32768}, levels),
             depth - levels, it->getLogOdds());
  }
  for (auto it = in.begin_leafs(), end = in.end_leafs(); it != end; ++it) {
    if (!in.isNodeOccupied(*it)) continue;
    const unsigned depth = it.getDepth();
    if (int(depth) < levels)
      throw Error("occupancy.pad: an occupied node of " + std::to_string(it.getSize()) + " m cannot be refined " +
                  std::to_string(levels) + " levels");
    const octomap::OcTreeKey k0 = min_corner(it.getKey(), depth, D);
    set_node(*out, to_out_key({int(k0[0]) - 32768, int(k0[1]) - 32768, int(k0[2]) - 32768}, levels),
             depth - levels, it->getLogOdds());
  }
  const float padded = out->getClampingThresMaxLog();
  for (int level = 1; level <= levels; ++level)
    for (const Cell& c : sets[level].cells) set_node(*out, to_out_key(c, levels - level), D - (levels - level), padded);
  out->updateInnerOccupancy();
  out->prune();
  return out;
}

}  // namespace cellmap::occupancy
