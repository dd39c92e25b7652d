// The tree's answers against the plain loops over every triangle, on meshes closed, open and overlapping.
#include <gtest/gtest.h>

#include <random>

#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/kit/triangle_bvh.hpp"

using cellmap::kit::point_triangle_distance;
using cellmap::kit::solid_angle;
using cellmap::kit::TriangleBvh;
using Tri = std::array<std::uint32_t, 3>;

namespace {

// A UV sphere (outward), its vertices repeated per triangle as assimp leaves them per normal; `keep_below`
// drops every triangle above that height (an open bowl).
void add_sphere(std::vector<Eigen::Vector3d>& v, std::vector<Tri>& t, const Eigen::Vector3d& c, double r,
                double keep_below = 1e9) {
  const int rings = 24, segments = 40;
  auto at = [&](int i, int j) -> Eigen::Vector3d {  // the poles and the seam exactly shared, so the sphere is closed
    if (i == 0 || i == rings) return c + Eigen::Vector3d(0, 0, i == 0 ? r : -r);
    const double th = M_PI * i / rings, ph = 2 * M_PI * (j % segments) / segments;
    return c + r * Eigen::Vector3d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
  };
  auto add = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& d) {
    if (std::max({a.z(), b.z(), d.z()}) > keep_below) return;
    const auto n = static_cast<std::uint32_t>(v.size());
    v.push_back(a), v.push_back(b), v.push_back(d);
    t.push_back({n, n + 1, n + 2});
  };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      if (i > 0) add(at(i, j), at(i + 1, j), at(i, j + 1));
      if (i < rings - 1) add(at(i, j + 1), at(i + 1, j), at(i + 1, j + 1));
    }
}

void expect_same_as_loops(const std::vector<Eigen::Vector3d>& v, const std::vector<Tri>& t, bool closed) {
  const TriangleBvh bvh(v, t);
  EXPECT_EQ(bvh.closed(), closed);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    double solid = 0, nearest = 1e9;
    for (const auto& f : t) {
      solid += solid_angle(v[f[0]] - p, v[f[1]] - p, v[f[2]] - p);
      nearest = std::min(nearest, point_triangle_distance(p, v[f[0]], v[f[1]], v[f[2]]));
    }
    ASSERT_NEAR(bvh.winding_number(p), solid / (4 * M_PI), 1e-9) << p.transpose();
    ASSERT_NEAR(bvh.distance(p, 1e9), nearest, 1e-12);
    ASSERT_NEAR(bvh.distance(p, 0.01), std::min(nearest, 0.01), 1e-12);
    for (const double r : {0.005, 0.02, 0.08}) ASSERT_EQ(bvh.within(p, r), nearest <= r) << r;
  }
}

}  // namespace

TEST(TriangleBvh, ClosedSphereMatchesTheLoops) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Tri> t;
  add_sphere(v, t, {0.02, -0.01, 0.03}, 0.2);
  expect_same_as_loops(v, t, true);
  const TriangleBvh bvh(v, t);
  EXPECT_NEAR(bvh.winding_number({0.02, -0.01, 0.03}), 1.0, 1e-9);
  EXPECT_NEAR(bvh.winding_number({0.3, 0.2, 0.1}), 0.0, 1e-9);
}

TEST(TriangleBvh, OpenBowlAndOverlappingSpheresMatchTheLoops) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Tri> t;
  add_sphere(v, t, {0, 0, 0}, 0.2, 0.08);  // a bowl: its rim is the open boundary
  expect_same_as_loops(v, t, false);
  add_sphere(v, t, {0.1, 0.05, 0.0}, 0.12);  // a ball through the bowl's wall
  expect_same_as_loops(v, t, false);
  std::vector<Eigen::Vector3d> w;
  std::vector<Tri> s;
  add_sphere(w, s, {0, 0, 0}, 0.2);
  add_sphere(w, s, {0.1, 0.05, 0.0}, 0.12);
  expect_same_as_loops(w, s, true);
  EXPECT_NEAR(TriangleBvh(w, s).winding_number({0.15, 0.05, 0.0}), 2.0, 1e-9);
}

namespace {

// winding_side against the exact winding number at points all through each ball it answers for; returns how
// many balls off the surface it was asked about and answered for.
std::pair<int, int> expect_sides_hold(const TriangleBvh& bvh, double radius) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.35, 0.35), unit(-1, 1);
  int asked = 0, told = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    if (bvh.distance(c, 1e9) <= radius) continue;  // the surface may cross the ball: not asked
    ++asked;
    EXPECT_EQ(bvh.winding_side(c, 0) > 0, bvh.winding_inside(c));
    const int side = bvh.winding_side(c, radius);
    if (side == 0) continue;
    ++told;
    for (int k = 0; k < 40; ++k) {
      Eigen::Vector3d q(unit(rng), unit(rng), unit(rng));
      if (q.norm() > 1) q.normalize();
      q = c + radius * q;
      EXPECT_EQ(std::abs(bvh.winding_number(q)) > 0.5, side > 0) << c.transpose() << " r " << radius;
    }
  }
  return {asked, told};
}

}  // namespace

TEST(TriangleBvh, WindingSideHoldsThroughTheBall) {
  std::vector<Eigen::Vector3d> v;
  std::vector<Tri> t;
  add_sphere(v, t, {0, 0, 0}, 0.2);
  const TriangleBvh sphere(v, t);
  // Closed: the number is constant off the surface, so every ball is told.
  const auto [asked, told] = expect_sides_hold(sphere, 0.03);
  EXPECT_EQ(told, asked);
  EXPECT_GT(asked, 300);  // measured 364 of 400
  std::vector<Eigen::Vector3d> bv;
  std::vector<Tri> bt;
  add_sphere(bv, bt, {0, 0, 0}, 0.2, 0.08);  // a bowl: near its rim the number moves off the surface
  const TriangleBvh bowl(bv, bt);
  ASSERT_FALSE(bowl.closed());
  // Away from the rim the bound tells; near it, not (measured: 358 of the 367 balls off the surface told).
  const auto [bowl_asked, bowl_told] = expect_sides_hold(bowl, 0.03);
  EXPECT_GT(bowl_told, 330);
  EXPECT_LT(bowl_told, bowl_asked);
}
