#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <array>
#include <memory>
#include <sstream>
#include <vector>

#include "cellmap/error.hpp"
#include "map_agreement.hpp"

using namespace cellmap;
using namespace cellmap::eval;

namespace {

using Voxel = std::array<int, 3>;

// The voxels (finest keys from the tree's centre) occupied, one update each; `prune` false keeps every voxel a
// leaf of its own, true merges full aligned 2x2x2 blocks into coarser leaves as a written map holds them.
OccupancyMap make_map(const std::vector<Voxel>& voxels, double resolution = 0.05, const std::string& frame = "base",
                      bool prune = false) {
  auto tree = std::make_shared<octomap::OcTree>(resolution);
  for (const auto& v : voxels)
    tree->updateNode(octomap::OcTreeKey(32768 + v[0], 32768 + v[1], 32768 + v[2]), true, /*lazy_eval=*/true);
  tree->updateInnerOccupancy();
  if (prune) tree->prune();
  OccupancyMap m;
  m.tree = tree;
  m.frame = frame;
  return m;
}

std::vector<Voxel> block(Voxel low, Voxel size) {
  std::vector<Voxel> out;
  for (int x = 0; x < size[0]; ++x)
    for (int y = 0; y < size[1]; ++y)
      for (int z = 0; z < size[2]; ++z) out.push_back({low[0] + x, low[1] + y, low[2] + z});
  return out;
}

std::string error_of(const OccupancyMap& a, const OccupancyMap& b) {
  try {
    compare_maps(a, b, 1);
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

// A 6x4x3 block against the same block one voxel further in x, plus one reference voxel 3 voxels from the map's block:
// 60 of the 72 voxels are the same (the block's x extent shrinks by one), every block voxel has a neighbour within
// one voxel, and the lone voxel agrees only from tolerance 3.
TEST(MapAgreement, ShiftByOneVoxel) {
  const OccupancyMap map = make_map(block({0, 0, 0}, {6, 4, 3}));
  auto shifted = block({1, 0, 0}, {6, 4, 3});
  shifted.push_back({8, 0, 0});
  const OccupancyMap reference = make_map(shifted);

  const MapAgreement one = compare_maps(map, reference, 1);
  EXPECT_EQ(one.map_voxels, 72u);
  EXPECT_EQ(one.reference_voxels, 73u);
  EXPECT_EQ(one.equal_voxels, 60u);
  EXPECT_EQ(one.map_agreeing, 72u);
  EXPECT_EQ(one.reference_agreeing, 72u);
  EXPECT_DOUBLE_EQ(one.resolution, 0.05);

  const MapAgreement zero = compare_maps(map, reference, 0);
  EXPECT_EQ(zero.equal_voxels, 60u);
  EXPECT_EQ(zero.map_agreeing, 60u);
  EXPECT_EQ(zero.reference_agreeing, 60u);

  EXPECT_EQ(compare_maps(map, reference, 2, 2).reference_agreeing, 72u);
  EXPECT_EQ(compare_maps(map, reference, 3, 2).reference_agreeing, 73u);
  // Chebyshev: a diagonal step of one voxel on every axis is one voxel away.
  EXPECT_EQ(compare_maps(make_map({{0, 0, 0}}), make_map({{1, -1, 1}}), 1).map_agreeing, 1u);
  EXPECT_EQ(compare_maps(make_map({{0, 0, 0}}), make_map({{2, 0, 0}}), 1).map_agreeing, 0u);
}

// Keys at the tree's edge: a neighbour offset must not wrap to the far side.
TEST(MapAgreement, EdgeOfTheTreeDoesNotWrap) {
  const OccupancyMap low = make_map({{-32768, 0, 0}});
  const OccupancyMap high = make_map({{32767, 0, 0}});
  EXPECT_EQ(compare_maps(low, high, 1).map_agreeing, 0u);
  EXPECT_EQ(compare_maps(low, make_map({{-32767, 0, 0}}), 1).map_agreeing, 1u);
}

// A pruned map holds coarse leaves: each stands for the finest voxels it covers.
TEST(MapAgreement, CoarseLeavesCountEveryFinestVoxel) {
  // 4x4x4 aligned to 4: one leaf two levels up; beside it a 2x2x2 block aligned to 2: one leaf a level up.
  auto voxels = block({0, 0, 0}, {4, 4, 4});
  const auto small = block({4, 0, 0}, {2, 2, 2});
  voxels.insert(voxels.end(), small.begin(), small.end());
  const OccupancyMap pruned = make_map(voxels, 0.05, "base", true);
  ASSERT_EQ(pruned.tree->getNumLeafNodes(), 2u) << "the test needs coarse leaves";
  const OccupancyMap flat = make_map(voxels);
  ASSERT_EQ(flat.tree->getNumLeafNodes(), 72u);

  const MapAgreement r = compare_maps(pruned, flat, 0);
  EXPECT_EQ(r.map_voxels, 72u);
  EXPECT_EQ(r.reference_voxels, 72u);
  EXPECT_EQ(r.equal_voxels, 72u);
  // One finest voxel of the big leaf against it: 1 of 64 + 8 agree with it exactly, 8 (its 2x2x2 corner) within 1.
  const MapAgreement corner = compare_maps(pruned, make_map({{0, 0, 0}}), 1);
  EXPECT_EQ(corner.equal_voxels, 1u);
  EXPECT_EQ(corner.map_agreeing, 8u);
  EXPECT_EQ(corner.reference_agreeing, 1u);
}

TEST(MapAgreement, RefusesOtherFramesResolutionsAndEmptyMaps) {
  const auto v = block({0, 0, 0}, {2, 1, 1});
  EXPECT_EQ(error_of(make_map(v, 0.05, "panda_link0"), make_map(v, 0.05, "base_link")),
            "eval.map_agreement: map is in frame 'panda_link0', reference in 'base_link': compare maps of the same "
            "frame");
  EXPECT_EQ(error_of(make_map(v, 0.025), make_map(v, 0.05)),
            "eval.map_agreement: map's finest resolution is 0.025 m, reference's 0.05 m: compare maps of the same "
            "resolution");
  EXPECT_EQ(error_of(make_map({}), make_map(v)),
            "eval.map_agreement: input 'map' holds no occupied voxel: no share of it can agree or disagree");
  EXPECT_EQ(error_of(make_map(v), make_map({})),
            "eval.map_agreement: input 'reference' holds no occupied voxel: no share of it can agree or disagree");
  // Beyond what a packed key's margin holds: refused, not wrapped (the node's bounds stop it at 5).
  EXPECT_THROW(compare_maps(make_map(v), make_map(v), 9), Error);
  // Free space alone is no occupied voxel either.
  auto free_only = std::make_shared<octomap::OcTree>(0.05);
  free_only->updateNode(octomap::OcTreeKey(32768, 32768, 32768), false);
  OccupancyMap free_map;
  free_map.tree = free_only;
  free_map.frame = "base";
  EXPECT_EQ(error_of(free_map, make_map(v)),
            "eval.map_agreement: input 'map' holds no occupied voxel: no share of it can agree or disagree");
}

// A file whose root's first child is an occupied leaf (one byte of child bits, OcTree::readBinary's format) stands
// for 2^45 finest voxels: refused before a set of them is built.
TEST(MapAgreement, RefusesAMapTooLargeToExpand) {
  std::stringstream bt;
  bt << "# Octomap OcTree binary file\nid OcTree\nsize 2\nres 0.05\ndata\n" << char(0x02) << char(0x00);
  auto tree = std::make_shared<octomap::OcTree>(0.05);
  ASSERT_TRUE(tree->readBinary(bt));
  ASSERT_EQ(tree->getNumLeafNodes(), 1u);
  OccupancyMap huge;
  huge.tree = tree;
  huge.frame = "base";
  EXPECT_EQ(error_of(huge, make_map({{0, 0, 0}})),
            "eval.map_agreement: input 'map' holds more than 33554432 occupied voxels at its finest resolution");
}
