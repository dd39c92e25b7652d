// The padding of the paper's Fig. 6 on a thin bar standing diagonally (the test) and on one voxel.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <cmath>

#include "build.hpp"
#include "pad.hpp"
#include "tree_ops.hpp"

using namespace cellmap::occupancy;

namespace {

// A 12 mm thick bar from A to B, leaning in all three axes.
const Eigen::Vector3f kA(0.013f, 0.021f, 0.007f), kB(0.613f, 0.521f, 0.707f);
constexpr float kRadius = 0.006f;

// Points on the bar's side and end caps: rings every `step` along the axis, `per_ring` points each.
std::vector<Eigen::Vector3f> bar_surface(float step, int per_ring, bool caps) {
  const Eigen::Vector3f axis = (kB - kA).normalized();
  const Eigen::Vector3f u = axis.unitOrthogonal(), v = axis.cross(u);
  const float length = (kB - kA).norm();
  std::vector<Eigen::Vector3f> out;
  const int rings = int(std::ceil(length / step));
  for (int i = 0; i <= rings; ++i) {
    const float t = std::min(length, i * step);
    const float twist = 0.7f * i;  // rings turned against each other, as a sampled mesh is
    for (int j = 0; j < per_ring; ++j) {
      const float a = twist + 2.0f * float(M_PI) * j / per_ring;
      out.push_back(kA + t * axis + kRadius * (std::cos(a) * u + std::sin(a) * v));
    }
  }
  if (caps)
    for (float r = 0; r < kRadius; r += 0.001f)
      for (int j = 0; j < 24; ++j) {
        const float a = 2.0f * float(M_PI) * j / 24;
        const Eigen::Vector3f off = r * (std::cos(a) * u + std::sin(a) * v);
        out.push_back(kA + off);
        out.push_back(kB + off);
      }
  return out;
}

bool in_occupied_voxel(const octomap::OcTree& tree, const Eigen::Vector3f& p) {
  const octomap::OcTreeNode* n = tree.search(p[0], p[1], p[2]);
  return n && tree.isNodeOccupied(n);
}

}  // namespace

TEST(Pad, DiagonalBarHasAGapWithoutPaddingAndNoneWithOneLevel) {
  // Sparse samples, as a spatial-mapping mesh sampled at about the voxel size gives.
  const auto sparse = bar_surface(0.04f, 6, false);
  auto map = mark_points(sparse, 0.05, {}, 2, "bar");
  const auto dense = bar_surface(0.001f, 36, true);
  ASSERT_GT(dense.size(), 20000u);

  std::size_t outside = 0;
  Eigen::Vector3f witness;
  for (const auto& p : dense)
    if (!in_occupied_voxel(*map, p)) { if (!outside) witness = p; ++outside; }
  EXPECT_GT(outside, 0u) << "the unpadded map should let part of the bar through";
  if (outside) std::printf("unpadded: %zu of %zu surface points outside every voxel, e.g. (%.4f %.4f %.4f)\n",
                           outside, dense.size(), witness[0], witness[1], witness[2]);

  PadStats st;
  auto padded = pad(*map, 1, &st);
  EXPECT_DOUBLE_EQ(padded->getResolution(), 0.025);
  ASSERT_EQ(st.added.size(), 1u);
  EXPECT_GT(st.added[0], 0u);
  std::size_t still_outside = 0;
  for (const auto& p : dense) still_outside += !in_occupied_voxel(*padded, p);
  EXPECT_EQ(still_outside, 0u);
  // The padding only grows the map: every original voxel is still occupied.
  for (auto it = map->begin_leafs(); it != map->end_leafs(); ++it) {
    const Eigen::Vector3f c(it.getX(), it.getY(), it.getZ());
    EXPECT_TRUE(in_occupied_voxel(*padded, c));
  }
}

TEST(Pad, OneVoxelGrowsByHalfAndQuarterVoxelShells) {
  auto map = make_tree(0.05, {});
  map->updateNode(0.12, 0.07, 0.33, true);
  PadStats st1, st2;
  auto p1 = pad(*map, 1, &st1);
  // 10 cm cube of 2.5 cm cells around the 5 cm voxel: 64 cells, 8 of them the voxel itself.
  ASSERT_EQ(st1.added.size(), 1u);
  EXPECT_EQ(st1.added[0], 56u);
  EXPECT_EQ(count_cells(*p1).occupied, 64u);
  // The original voxel is stored as one pruned 5 cm node, the shell as 2.5 cm leaves.
  std::size_t coarse = 0, fine = 0;
  for (auto it = p1->begin_leafs(); it != p1->end_leafs(); ++it) (it.getDepth() == 15 ? coarse : fine)++;
  EXPECT_EQ(coarse, 1u);
  EXPECT_EQ(fine, 56u);

  auto p2 = pad(*map, 2, &st2);
  EXPECT_DOUBLE_EQ(p2->getResolution(), 0.0125);
  ASSERT_EQ(st2.added.size(), 2u);
  EXPECT_EQ(st2.added[0], 56u);
  EXPECT_EQ(st2.added[1], 1000u - 512u);  // 10 cm cube in 1.25 cm cells grown by one cell
  EXPECT_EQ(count_cells(*p2).occupied, 1000u);  // a 12.5 cm cube of 1.25 cm cells
  // Level 0 returns the same map.
  auto p0 = pad(*map, 0);
  EXPECT_EQ(leaves_of(*p0), leaves_of(*map));
}

TEST(Pad, KeepsFreeSpaceAndPadsOverIt) {
  auto map = make_tree(0.05, {});
  for (double x = 0; x < 0.5; x += 0.05)
    for (double y = 0; y < 0.5; y += 0.05) map->updateNode(x + 0.01, y + 0.01, 0.01, false);
  map->updateNode(0.26, 0.26, 0.01, true);
  map->updateInnerOccupancy();
  const CellCounts before = count_cells(*map);
  auto padded = pad(*map, 1);
  const CellCounts after = count_cells(*padded);
  // The shell's two middle layers of 2.5 cm cells (4 x 4 x 2, less the voxel's own 8) lie in the free
  // layer and turn occupied; its top and bottom layers reach unknown space.
  EXPECT_EQ(after.occupied, 64u);
  EXPECT_EQ(after.free, before.free * 8 - 24);
}
