// occupancy.build's two paths against OctoMap's own insertion, cell for cell.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "build.hpp"
#include "cellmap/error.hpp"
#include "key_table.hpp"
#include "room.hpp"

using namespace cellmap::occupancy;

namespace {

octomap::Pointcloud to_octomap(const std::vector<Eigen::Vector3f>& pts) {
  octomap::Pointcloud pc;
  for (const auto& p : pts) pc.push_back(p[0], p[1], p[2]);
  return pc;
}

void expect_same_tree(octomap::OcTree& ours, octomap::OcTree& peer) {
  ours.prune();
  peer.prune();
  const auto a = leaves_of(ours), b = leaves_of(peer);
  ASSERT_EQ(a.size(), b.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += !(a[i] == b[i]);
  EXPECT_EQ(differ, 0u);
  const CellCounts ca = count_cells(ours), cb = count_cells(peer);
  EXPECT_EQ(ca.occupied, cb.occupied);
  EXPECT_EQ(ca.free, cb.free);
}

}  // namespace

TEST(Keys, MortonRoundTripAndChildOrder) {
  octomap::OcTreeKey k(40000, 123, 65535);
  EXPECT_EQ(from_morton(morton(pack(k))), pack(k));
  // The top three bits of the code are the root's child index: x + 2y + 4z of the keys' top bits.
  const std::uint64_t m = morton(pack(k));
  EXPECT_EQ(m >> 45, 1u + 0u + 4u);
}

TEST(Mark, SameTreeAsUpdateNodeOnUniqueKeys) {
  const auto pts = room::cloud(60000);
  SensorModel model;
  MarkStats st;
  auto ours = mark_points(pts, 0.05, model, 2, "cloud", &st);
  octomap::OcTree peer(0.05);
  octomap::KeySet keys;
  for (const auto& p : pts) {
    octomap::OcTreeKey k;
    ASSERT_TRUE(peer.coordToKeyChecked(p[0], p[1], p[2], k));
    keys.insert(k);
  }
  for (const auto& k : keys) peer.updateNode(k, true);
  EXPECT_EQ(st.voxels, keys.size());
  EXPECT_GT(keys.size(), 10000u);
  expect_same_tree(*ours, peer);
  EXPECT_EQ(count_cells(*ours).free, 0u);  // marking never invents free space
}

TEST(Mark, RejectsBadPoints) {
  std::vector<Eigen::Vector3f> pts = {{0, 0, 0}, {1, 1, 1}, {NAN, 0, 0}};
  try {
    mark_points(pts, 0.05, {}, 1, "cloud.pcd");
    FAIL();
  } catch (const cellmap::Error& e) {
    EXPECT_STREQ(e.what(), "cloud.pcd: point 2 is not finite");
  }
  pts[2] = {5000, 0, 0};  // beyond 32768 * 5 cm
  EXPECT_THROW(mark_points(pts, 0.05, {}, 2, "c"), cellmap::Error);
  EXPECT_THROW(mark_points({}, 0.05, {}, 2, "c"), cellmap::Error);
}

class RaycastEqual : public ::testing::TestWithParam<double> {};

TEST_P(RaycastEqual, SameCellsAsInsertPointCloudDiscretized) {
  const double max_range = GetParam();
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<RayScan> scans;
  for (unsigned i = 0; i < 6; ++i) clouds.push_back(room::scan(room::origin(i), 1500, 50 + i));
  for (unsigned i = 0; i < 6; ++i) scans.push_back({room::origin(i), clouds[i]});
  SensorModel model;
  model.prob_hit = 0.75;  // a non-default model must reach the tree too
  model.clamp_max = 0.95;
  RaycastStats st;
  auto ours = raycast_scans(scans, 0.05, model, max_range, 2, "scans", &st);

  auto peer = make_tree(0.05, model);
  for (unsigned i = 0; i < 6; ++i) {
    const auto& o = scans[i].origin;
    peer->insertPointCloud(to_octomap(clouds[i]), octomap::point3d(o[0], o[1], o[2]), max_range, false, true);
  }
  const CellCounts c = count_cells(*peer);
  EXPECT_GT(c.free, 10 * c.occupied);  // the scans really carve space
  expect_same_tree(*ours, *peer);
  EXPECT_EQ(st.points, 9000u);
}

INSTANTIATE_TEST_SUITE_P(MaxRange, RaycastEqual, ::testing::Values(-1.0, 2.0));

TEST(Raycast, SingleThreadEqualsTwo) {
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<RayScan> scans;
  for (unsigned i = 0; i < 5; ++i) clouds.push_back(room::scan(room::origin(i), 2000, 90 + i));
  for (unsigned i = 0; i < 5; ++i) scans.push_back({room::origin(i), clouds[i]});
  auto a = raycast_scans(scans, 0.1, {}, -1, 1, "s");
  auto b = raycast_scans(scans, 0.1, {}, -1, 3, "s");
  EXPECT_EQ(leaves_of(*a), leaves_of(*b));
}

TEST(Raycast, RejectsBadScan) {
  std::vector<Eigen::Vector3f> pts = {{1, 1, 1}, {1, 2, NAN}};
  std::vector<RayScan> scans = {{{0, 0, 0}, pts}};
  try {
    raycast_scans(scans, 0.05, {}, -1, 1, "scans");
    FAIL();
  } catch (const cellmap::Error& e) {
    EXPECT_STREQ(e.what(), "scans: scan 0: point 1 is not finite");
  }
}

// `n` room scans of `points` points each, from the room's first origins; the clouds stay alive with the scans.
struct RoomScans {
  std::vector<std::vector<Eigen::Vector3f>> clouds;
  std::vector<RayScan> scans;
  RoomScans(unsigned n, std::size_t points, unsigned seed) {
    for (unsigned i = 0; i < n; ++i) clouds.push_back(room::scan(room::origin(i), points, seed + i));
    for (unsigned i = 0; i < n; ++i) scans.push_back({room::origin(i), clouds[i]});
  }
};

// Cropping to the reach keeps exactly the finest cells whose centres are within the radius, coarse free leaves
// across the sphere included (they are split, not kept or dropped whole).
TEST(Crop, KeepsTheCellsWithinTheRadius) {
  const RoomScans room_scans(3, 3000, 40);
  auto tree = raycast_scans(room_scans.scans, 0.1, {}, -1, 2, "s");
  const double radius = 1.3;
  // Every finest cell of the uncropped tree, counted by which side of the sphere its centre lies.
  std::uint64_t in_occupied = 0, in_free = 0, out = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it) {
    const double h = it.getSize() / 2, step = tree->getResolution();
    const auto c = it.getCoordinate();
    for (double x = c.x() - h + step / 2; x < c.x() + h; x += step)
      for (double y = c.y() - h + step / 2; y < c.y() + h; y += step)
        for (double z = c.z() - h + step / 2; z < c.z() + h; z += step) {
          if (x * x + y * y + z * z > radius * radius) ++out;
          else if (tree->isNodeOccupied(*it)) ++in_occupied;
          else ++in_free;
        }
  }
  ASSERT_GT(out, 0u);
  ASSERT_GT(in_free, 0u);
  const std::uint64_t dropped = crop_to_sphere(*tree, radius);
  EXPECT_EQ(dropped, out);
  const CellCounts after = count_cells(*tree);
  EXPECT_EQ(after.occupied, in_occupied);
  EXPECT_EQ(after.free, in_free);
}
