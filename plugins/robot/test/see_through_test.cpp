// The see-through test on a scene whose answer is known: a 20 cm box on the floor, a wall 1 m behind it, seen
// from three standpoints. The box's own model, where the box is, is seen (its front) or hidden (its back), never
// seen through; the same model put where the rays passed to the wall is seen through.
#include <gtest/gtest.h>

#include <cmath>

#include "see_through.hpp"

namespace cellmap::robot {
namespace {

constexpr double kHalf = 0.1;  // the box: x, y in [-0.1, 0.1], z in [0, 0.2]

// The box's surface sampled every 5 mm, with outward normals, in its own frame.
PointCloud box_model() {
  PointCloud c;
  c.frame = "box";
  for (int face = 0; face < 6; ++face) {
    const int axis = face / 2;
    const double side = face % 2 ? 1 : -1;
    for (double u = -kHalf + 0.0025; u < kHalf; u += 0.005)
      for (double v = -kHalf + 0.0025; v < kHalf; v += 0.005) {
        Eigen::Vector3d p, n = Eigen::Vector3d::Zero();
        p[axis] = side * kHalf;
        p[(axis + 1) % 3] = u;
        p[(axis + 2) % 3] = v;
        n[axis] = side;
        p.z() += kHalf;
        c.points.push_back(p.cast<float>());
        c.normals.push_back(n.cast<float>());
      }
  }
  return c;
}

// Where the ray o + t d first meets the box (true box at the origin) or the wall x = 1.0, or nothing before 4 m.
bool first_hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d, Eigen::Vector3d& hit) {
  double t0 = 0, t1 = 4;
  const Eigen::Vector3d lo(-kHalf, -kHalf, 0), hi(kHalf, kHalf, 2 * kHalf);
  bool box = true;
  for (int a = 0; a < 3 && box; ++a) {
    if (std::abs(d[a]) < 1e-12) {
      box = o[a] >= lo[a] && o[a] <= hi[a];
      continue;
    }
    double u = (lo[a] - o[a]) / d[a], v = (hi[a] - o[a]) / d[a];
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    box = t0 <= t1;
  }
  if (box) {
    hit = o + t0 * d;
    return true;
  }
  if (d.x() <= 0) return false;
  const double t = (1.0 - o.x()) / d.x();
  hit = o + t * d;
  return t < 4;
}

// Three standpoints 2 m in front of the box, 1.6 m up, each a fan of rays over the box and the wall behind it.
// The map is every ray's end.
void scene(ScanSet& scans, PointCloud& map) {
  auto cloud = std::make_shared<PointCloud>();
  for (double y0 : {-0.8, 0.0, 0.8}) {
    ScanSet::Scan s;
    s.origin = Eigen::Vector3d(-2.0, y0, 1.6);
    s.begin = cloud->points.size();
    for (double ty = -0.5; ty <= 0.5; ty += 0.004)
      for (double tz = -1.0; tz <= -0.2; tz += 0.004) {
        const Eigen::Vector3d target(0, y0 + ty * 2, 1.6 + tz * 2);
        Eigen::Vector3d hit;
        if (first_hit(s.origin, (target - s.origin).normalized(), hit)) cloud->points.push_back(hit.cast<float>());
      }
    s.end = cloud->points.size();
    scans.scans.push_back(s);
  }
  scans.cloud = cloud;
  map.points = cloud->points;
}

TEST(SeeThrough, TheModelWhereTheBoxIsIsNotSeenThrough) {
  ScanSet scans;
  PointCloud map;
  scene(scans, map);
  const PointCloud model = box_model();
  const SeenThrough at = seen_through(model, Eigen::Isometry3d::Identity(), scans, map, 2);
  EXPECT_EQ(at.samples, model.size());
  EXPECT_GT(at.rays, 10000u);
  EXPECT_EQ(at.seen_through, 0u);
  // 30 cm to the side, where the rays went on to the wall: its faces towards the standpoints are seen through.
  Eigen::Isometry3d aside = Eigen::Isometry3d::Identity();
  aside.translation() = Eigen::Vector3d(0, 0.3, 0);
  const SeenThrough off = seen_through(model, aside, scans, map, 2);
  // The front and the top face the standpoints, 2 of the 6 faces, less their rims (measured 2493 of 9600).
  EXPECT_GT(off.share(), 0.2) << off.seen_through << " of " << off.samples;
  EXPECT_LT(off.share(), 1.0 / 3) << off.seen_through << " of " << off.samples;
  EXPECT_NEAR(off.centre.y(), 0.0, 0.1);  // in the model's own frame
  // One or two threads: the same samples.
  EXPECT_EQ(seen_through(model, aside, scans, map, 1).seen_through, off.seen_through);
}

TEST(SeeThrough, ASampleTheMapHasAPointNearIsSeenNotSeenThrough) {
  ScanSet scans;
  PointCloud map;
  scene(scans, map);
  Eigen::Isometry3d aside = Eigen::Isometry3d::Identity();
  aside.translation() = Eigen::Vector3d(0, 0.3, 0);
  const PointCloud model = box_model();
  // A map that also holds the moved box's surface: the frames' rays through it are then those of frames that saw
  // it a little off, and nothing is seen through.
  PointCloud both = map;
  for (const auto& p : model.points) both.points.push_back((aside * p.cast<double>()).cast<float>());
  EXPECT_EQ(seen_through(model, aside, scans, both, 2).seen_through, 0u);
}

// Hostile scans: a NaN point casts no ray; a scan naming points past its cloud is refused with its numbers.
TEST(SeeThrough, ANanRayIsSkippedAndABadScanRefused) {
  ScanSet scans;
  PointCloud map;
  scene(scans, map);
  const PointCloud model = box_model();
  const std::size_t clean = seen_through(model, Eigen::Isometry3d::Identity(), scans, map, 2).rays;
  auto cloud = std::make_shared<PointCloud>(*scans.cloud);
  cloud->points[scans.scans[0].begin] = Eigen::Vector3f::Constant(std::nanf(""));
  scans.cloud = cloud;
  const SeenThrough st = seen_through(model, Eigen::Isometry3d::Identity(), scans, map, 2);
  EXPECT_EQ(st.seen_through, 0u);
  EXPECT_EQ(st.rays + 1, clean);  // the scan's first point is one of the rays each scan's stride keeps
  scans.scans[1].end = cloud->points.size() + 5;
  try {
    seen_through(model, Eigen::Isometry3d::Identity(), scans, map, 2);
    FAIL() << "a scan past its cloud was not refused";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("scan 1 names points ["), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cellmap::robot
