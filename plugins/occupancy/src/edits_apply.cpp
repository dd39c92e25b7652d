#include <fmt/format.h>

#include "cellmap/error.hpp"
#include "edits.hpp"

namespace cellmap::occupancy {
namespace {

octomap::OcTreeKey snap(const octomap::OcTree& tree, const Eigen::Vector3d& p, const VoxelEdit& e) {
  octomap::OcTreeKey k;
  if (!tree.coordToKeyChecked(p[0], p[1], p[2], k))
    throw Error(fmt::format("{}: {} ({}, {}, {}) is outside the map", e.source, to_string(e.op), p[0], p[1], p[2]));
  return k;
}

bool occupied(const octomap::OcTree& tree, const octomap::OcTreeKey& k) {
  const octomap::OcTreeNode* n = tree.search(k);
  return n && tree.isNodeOccupied(n);
}

constexpr std::uint64_t kMaxBoxVoxels = 50'000'000;

}  // namespace

void apply_edits(octomap::OcTree& tree, const VoxelEditSet& set, bool strict, EditStats* stats) {
  EditStats local;
  EditStats& s = stats ? *stats : local;
  const float occ = tree.getClampingThresMaxLog(), free = tree.getClampingThresMinLog();
  for (const VoxelEdit& e : set.edits) {
    const std::string op(to_string(e.op));
    s.edits[op] += 1;
    switch (e.op) {
      case VoxelEdit::Op::Add:
        tree.setNodeValue(snap(tree, e.a, e), occ, true);
        s.voxels[op] += 1;
        break;
      case VoxelEdit::Op::Remove:
      case VoxelEdit::Op::Move: {
        const octomap::OcTreeKey from = snap(tree, e.a, e);
        const octomap::OcTreeKey to = e.op == VoxelEdit::Op::Move ? snap(tree, e.b, e) : from;
        if (!occupied(tree, from)) {
          if (strict)
            throw Error(fmt::format("{}: {} from ({}, {}, {}): no occupied voxel there", e.source, op, e.a[0],
                                    e.a[1], e.a[2]));
          ++s.skipped;
          break;
        }
        tree.setNodeValue(from, free, true);
        if (e.op == VoxelEdit::Op::Move) tree.setNodeValue(to, occ, true);
        s.voxels[op] += 1;
        break;
      }
      case VoxelEdit::Op::FillBox:
      case VoxelEdit::Op::ClearBox: {
        const octomap::OcTreeKey lo = snap(tree, e.a, e), hi = snap(tree, e.b, e);
        std::uint64_t n = 1;
        for (int i = 0; i < 3; ++i) n *= std::uint64_t(hi[i] - lo[i] + 1);
        if (n > kMaxBoxVoxels)
          throw Error(fmt::format("{}: {} spans {} voxels (at most {})", e.source, op, n, kMaxBoxVoxels));
        const float v = e.op == VoxelEdit::Op::FillBox ? occ : free;
        octomap::OcTreeKey k;
        for (unsigned x = lo[0]; x <= hi[0]; ++x)
          for (unsigned y = lo[1]; y <= hi[1]; ++y)
            for (unsigned z = lo[2]; z <= hi[2]; ++z) {
              k[0] = x; k[1] = y; k[2] = z;
              tree.setNodeValue(k, v, true);
            }
        s.voxels[op] += std::int64_t(n);
        break;
      }
    }
  }
  tree.updateInnerOccupancy();
  tree.prune();
}

}  // namespace cellmap::occupancy
