// occupancy.coverage's stages on the synthetic room (room.hpp): the grid walk against a dense sampling of the
// segment, and what a walk on one side of the table leaves unseen, where it says to stand, and what walking the
// other side then leaves.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "cellmap/error.hpp"
#include "coverage_cast.hpp"
#include "coverage_level.hpp"
#include "coverage_measure.hpp"
#include "coverage_standpoints.hpp"
#include "room.hpp"

using namespace cellmap;
using namespace cellmap::occupancy;

namespace {

// The robot's base on the table top's centre: the room moved so that it is the origin.
const Eigen::Vector3d kBase(1.8, 1.4, 0.75);

CoverageGrid grid_about_base(double leaf = 0.1) { return CoverageGrid({-4.3, -4.3, -1.3}, {4.3, 4.3, 1.8}, leaf); }

ScanSet scans_from(const std::vector<Eigen::Vector3f>& origins, std::size_t n) {
  auto cloud = std::make_shared<PointCloud>();
  ScanSet s;
  for (std::size_t v = 0; v < origins.size(); ++v) {
    const auto pts = room::scan(origins[v], n, 50 + unsigned(v));
    ScanSet::Scan sc;
    sc.origin = origins[v].cast<double>();
    sc.begin = cloud->points.size();
    cloud->points.insert(cloud->points.end(), pts.begin(), pts.end());
    sc.end = cloud->points.size();
    s.scans.push_back(sc);
  }
  s.cloud = cloud;
  return s;
}

// Heads at 1.6 m on the room's +y side (y 2.2 to 4.4), or on its -y side (y 0.3 to 0.7): the table spans y 1.0-1.8.
std::vector<Eigen::Vector3f> heads(bool far_side, int n) {
  std::vector<Eigen::Vector3f> out;
  for (int i = 0; i < n; ++i) {
    const float x = 0.6f + 4.8f * float(i) / float(n - 1);
    out.push_back({x, far_side ? 0.3f + 0.4f * float(i % 2) : 2.2f + 2.2f * float(i % 3) / 2, 1.6f});
  }
  return out;
}

struct Result {
  Coverage cov;
  std::vector<Standpoint> stands;
};

Result measure(const ScanSet& scans) {
  CoverageGrid g = grid_about_base();
  CastOptions o;
  o.reach = 1.3;
  o.threads = 2;
  cast_scans(g, scans, Eigen::Isometry3d(Eigen::Translation3d(-kBase)), o, "scans");
  Result r{measure_coverage(g, 1.3), {}};
  std::vector<std::uint8_t> unseen(g.size(), 0);
  for (std::size_t c : r.cov.unseen) unseen[c] = 1;
  StandpointOptions so;
  so.walked = 1.3 + 0.1 * std::sqrt(3.0);  // as the node sets it: the reach and a cell's diagonal
  r.stands = find_standpoints(g, unseen_patches(g, r.cov.unseen), unseen, so);
  return r;
}

}  // namespace

TEST(CoverageWalk, EveryCellTheSegmentCrossesInOrder) {
  const CoverageGrid g = grid_about_base(0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng) * 0.4), b(u(rng), u(rng), u(rng) * 0.4);
    std::vector<std::size_t> walked;
    walk_segment(g, a, b, false, [&](std::size_t c) { walked.push_back(c); return true; });
    // A dense sampling of the segment: its cells in order, each once.
    std::vector<std::size_t> sampled;
    for (int k = 0; k <= 200000; ++k) {
      int c[3];
      if (!g.cell_of(a + (b - a) * (k / 200000.0), c)) continue;
      const std::size_t i = g.index(c[0], c[1], c[2]);
      if (sampled.empty() || sampled.back() != i) sampled.push_back(i);
    }
    // The walk holds every sampled cell, in the same order; a cell the sampling skipped (the segment clipping a
    // corner for less than a sample) may be between them.
    std::size_t at = 0;
    for (std::size_t c : walked)
      if (at < sampled.size() && c == sampled[at]) ++at;
    EXPECT_EQ(at, sampled.size()) << "trial " << trial;
    EXPECT_LE(walked.size(), sampled.size() + 4) << "trial " << trial;
    std::set<std::size_t> once(walked.begin(), walked.end());
    EXPECT_EQ(once.size(), walked.size()) << "trial " << trial;
  }
}

TEST(CoverageWalk, LeavesTheLastCellOutWhenAsked) {
  const CoverageGrid g = grid_about_base(0.1);
  std::vector<std::size_t> all, but_last;
  const Eigen::Vector3d a(-2.05, 0.05, 0.05), b(0.95, 0.05, 0.05);
  walk_segment(g, a, b, false, [&](std::size_t c) { all.push_back(c); return true; });
  walk_segment(g, a, b, true, [&](std::size_t c) { but_last.push_back(c); return true; });
  ASSERT_EQ(all.size(), 31u);  // x cells -21 .. 9
  EXPECT_EQ(but_last.size(), 30u);
  EXPECT_TRUE(std::equal(but_last.begin(), but_last.end(), all.begin()));
}

TEST(Coverage, OneSideOfTheTableLeavesItsOtherSideUnseenAndSaysWhereToStand) {
  const Result near = measure(scans_from(heads(false, 12), 60000));
  // The table's -y face and the floor behind it are out of sight from the +y side: measured 0.128 (122 of 956
  // cells), the eye at (-0.10, -1.12, 1.60).
  EXPECT_NEAR(near.cov.share(), 0.128, 0.03);
  EXPECT_GT(near.cov.seen, 200u);
  ASSERT_FALSE(near.stands.empty());
  const Standpoint& s = near.stands.front();
  // Base frame: the table's -y face is at y -0.4; the eye stands beyond it at head height, looking back at it.
  EXPECT_LT(s.eye.y(), -0.4);
  EXPECT_NEAR(s.eye.z(), 1.6, 1e-9);
  EXPECT_GT(s.look.y() / s.look.head<2>().norm(), 0.5);  // facing +y, towards the table, more than sideways
  EXPECT_LT(s.look.z(), 0);

  EXPECT_NEAR(s.look.norm(), 1.0, 1e-9);
  EXPECT_GT(s.seen_cells, 0u);

  // Walking the other side too: most of what was unseen is seen (measured 0.001: 1 of 1094 cells).
  auto both = heads(false, 12);
  const auto far = heads(true, 12);
  both.insert(both.end(), far.begin(), far.end());
  const Result all = measure(scans_from(both, 60000));
  EXPECT_LT(all.cov.share(), near.cov.share() / 3);
  EXPECT_LT(all.cov.share(), 0.01);
  EXPECT_GT(all.cov.seen, near.cov.seen);

}

TEST(Coverage, SameOnOneThreadAndTwo) {
  const ScanSet scans = scans_from(heads(false, 6), 20000);
  CoverageGrid a = grid_about_base(), b = grid_about_base();
  CastOptions o;
  o.threads = 1;
  const Eigen::Isometry3d to_base(Eigen::Translation3d(-kBase));
  const CastStats sa = cast_scans(a, scans, to_base, o, "scans");
  o.threads = 2;
  const CastStats sb = cast_scans(b, scans, to_base, o, "scans");
  EXPECT_EQ(sa.rays, sb.rays);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a.at(i) != b.at(i);
  EXPECT_EQ(differ, 0u);
}

TEST(Coverage, NonFinitePointNamesItsScanAndPoint) {
  ScanSet scans = scans_from(heads(false, 3), 100);
  auto cloud = std::make_shared<PointCloud>(*scans.cloud);
  cloud->points[scans.scans[1].begin + 7].x() = std::numeric_limits<float>::quiet_NaN();
  scans.cloud = cloud;
  CoverageGrid g = grid_about_base();
  try {
    cast_scans(g, scans, Eigen::Isometry3d::Identity(), CastOptions{}, "occupancy.coverage: scans");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "occupancy.coverage: scans: scan 1, point 7 is not finite");
  }
}

// The grid's frame for a robot that is not standing: the base frame turned so that its z is the map's up, the eye
// at the walk's own height; within kLevelDeg the base frame itself.
TEST(CoverageLevel, AHangingOrWallMountedBaseGetsALevelGridAndTheWalksEyeHeight) {
  ScanSet scans;
  for (double h : {1.5, 1.6, 1.7, 1.62, 1.58}) {
    ScanSet::Scan s;
    s.origin = {0.5, -1.5, h};  // map frame, z up
    scans.scans.push_back(s);
  }
  const auto base_at = [](const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
    Eigen::Isometry3d base_in_map = Eigen::Isometry3d::Identity();
    base_in_map.linear() = r;
    base_in_map.translation() = t;
    return Eigen::Isometry3d(base_in_map.inverse());  // map -> base, as robot.register gives it
  };
  // On a table 0.75 m up: the base frame, the eye the walk's 1.6 m above the floor, not head_height above the
  // table top; the floor under the table.
  const Eigen::Isometry3d on_table = base_at(Eigen::Matrix3d::Identity(), {0, 0, 0.75});
  GridFrame f = grid_frame(&on_table, scans, 1.6);
  EXPECT_EQ(f.turn, Eigen::Matrix3d::Identity());
  EXPECT_EQ(f.turn_deg, 0);
  EXPECT_NEAR(f.eye, 0.85, 1e-12);
  EXPECT_NEAR(f.floor, -0.75, 1e-12);
  // Tilted 5 degrees by its registration: still the base frame.
  const Eigen::Isometry3d tilted = base_at(Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d::UnitX()).matrix(), {0, 0, 0});
  f = grid_frame(&tilted, scans, 1.6);
  EXPECT_EQ(f.turn, Eigen::Matrix3d::Identity());
  EXPECT_EQ(f.turn_deg, 0);
  // Hanging upside down 2 m up: the grid's z is the map's up, the eye the walk's median (1.6 m), 0.4 m below
  // the base, the floor 1.6 m below that.
  const Eigen::Isometry3d hanging = base_at(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).matrix(), {0, 0, 2.0});
  f = grid_frame(&hanging, scans, 1.6);
  EXPECT_NEAR(f.turn_deg, 180, 1e-9);
  EXPECT_NEAR(f.eye, -0.4, 1e-9);
  EXPECT_NEAR(f.floor, -2.0, 1e-9);
  const Eigen::Vector3d up_in_base = hanging.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE((f.turn * up_in_base).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  EXPECT_TRUE((f.turn * f.turn.transpose()).isApprox(Eigen::Matrix3d::Identity(), 1e-12));
  EXPECT_NEAR(f.turn.determinant(), 1, 1e-12);
  // A scan origin seen from the grid: its height is the eye's.
  EXPECT_NEAR((f.turn * (hanging * scans.scans[1].origin)).z(), -0.4, 1e-9);
  // On a wall's face, the base's z horizontal and its x pointing up: the base's y is laid level instead.
  Eigen::Matrix3d wall;
  wall.col(0) = Eigen::Vector3d::UnitZ();   // base x: up
  wall.col(1) = -Eigen::Vector3d::UnitY();
  wall.col(2) = Eigen::Vector3d::UnitX();   // base z: out of the wall
  const Eigen::Isometry3d on_wall = base_at(wall, {-1, 0, 1.0});
  f = grid_frame(&on_wall, scans, 1.6);
  EXPECT_NEAR(f.turn_deg, 90, 1e-9);
  EXPECT_NEAR(f.eye, 0.6, 1e-9);
  EXPECT_TRUE((f.turn * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_NEAR(f.turn.determinant(), 1, 1e-12);
  // On a plate tilted 30 degrees about y, 0.6 m up: a turn that is not its own inverse. A point of the map seen
  // from the grid keeps its height above the base's origin, and the base's x is laid level in the xz plane.
  const Eigen::Isometry3d plate = base_at(Eigen::AngleAxisd(M_PI / 6, Eigen::Vector3d::UnitY()).matrix(), {0.2, 0.1, 0.6});
  f = grid_frame(&plate, scans, 1.6);
  EXPECT_NEAR(f.turn_deg, 30, 1e-9);
  const Eigen::Vector3d p(1.3, -0.7, 1.9);
  EXPECT_NEAR((f.turn * (plate * p)).z(), 1.9 - 0.6, 1e-12);
  EXPECT_NEAR(f.eye, 1.0, 1e-12);
  EXPECT_NEAR(f.floor, -0.6, 1e-12);
  const Eigen::Vector3d x_in_map = plate.linear().transpose() * (f.turn.transpose() * Eigen::Vector3d::UnitX());
  EXPECT_TRUE(x_in_map.isApprox(Eigen::Vector3d::UnitX(), 1e-12)) << x_in_map.transpose();
  // The bound: 9.9 degrees keeps the base frame, 10.1 turns it.
  for (const double deg : {9.9, 10.1}) {
    const Eigen::Isometry3d b = base_at(Eigen::AngleAxisd(deg * M_PI / 180, Eigen::Vector3d::UnitX()).matrix(), {0, 0, 0});
    EXPECT_EQ(grid_frame(&b, scans, 1.6).turn_deg > 0, deg > kLevelDeg) << deg;
  }
  // Without a transform the scans are in the base frame, taken as level: the eye is their median height, not
  // head_height nor their mean.
  ScanSet uneven;
  for (double h : {1.2, 1.45, 1.5, 1.9, 2.3}) {
    ScanSet::Scan s;
    s.origin = {0, 0, h};
    uneven.scans.push_back(s);
  }
  f = grid_frame(nullptr, uneven, 1.7);
  EXPECT_EQ(f.turn_deg, 0);
  EXPECT_NEAR(f.eye, 1.5, 1e-12);
  EXPECT_NEAR(f.floor, -0.2, 1e-12);
}
