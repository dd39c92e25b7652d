#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "cellmap/error.hpp"
#include "mesh_sampling.hpp"
#include "test_util.hpp"

namespace cellmap::mapping {
namespace {

using test::error_of;

// Upper critical value of chi-square with k degrees of freedom at p = 0.001 (Wilson-Hilferty).
double chi2_critical_001(double k) {
  const double z = 3.0902;
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1.0 - a + z * std::sqrt(a), 3.0);
}

// Chi-square of counts per cell against expectations proportional to `weight` (n draws in all).
double chi2_against(const std::vector<double>& count, const std::vector<double>& weight, double n) {
  double total = 0, chi2 = 0;
  for (double w : weight) total += w;
  for (std::size_t k = 0; k < count.size(); ++k) {
    const double e = n * weight[k] / total;
    chi2 += (count[k] - e) * (count[k] - e) / e;
  }
  return chi2;
}

// `count` points with seed `seed` on two threads; `source` receives each point's triangle.
PointCloud sample_with_sources(const TriangleMesh& m, std::size_t count, std::uint64_t seed,
                               std::vector<std::uint32_t>& source) {
  SampleOptions o;
  o.count = count;
  o.seed = seed;
  PointCloud c = sample_mesh(m, o, 2, "mesh", &source);
  EXPECT_EQ(c.size(), count);
  EXPECT_EQ(source.size(), count);
  return c;
}

// Triangle i lives alone in the strip x in [10 i + 2, 10 i + 7], so a point's strip names its triangle (the
// margins keep float rounding of a point on an edge inside the strip).
TriangleMesh strip_mesh(const std::vector<std::array<Eigen::Vector2f, 3>>& tris) {
  TriangleMesh m;
  for (std::size_t i = 0; i < tris.size(); ++i) {
    for (const auto& v : tris[i]) m.vertices.emplace_back(10.0f * i + 2.0f + v.x(), v.y(), 0.5f * v.x());
    const auto b = static_cast<std::uint32_t>(3 * i);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  return m;
}

TEST(MeshSampler, PointsPerTriangleFollowAreaChiSquare) {
  std::vector<std::array<Eigen::Vector2f, 3>> tris;
  for (int i = 0; i < 200; ++i) {
    const float w = 0.05f + 0.02f * (i % 37), h = 0.1f + 0.05f * (i % 11);  // areas over two decades
    tris.push_back({Eigen::Vector2f(0, 0), Eigen::Vector2f(w, 0.3f * h), Eigen::Vector2f(0.2f * w, h)});
  }
  const TriangleMesh m = strip_mesh(tris);
  const std::size_t n = 400000;
  std::vector<std::uint32_t> tri_of;
  const PointCloud c = sample_with_sources(m, n, 7, tri_of);
  const auto area = triangle_areas(m, 1, "strips");
  std::vector<double> count(tris.size(), 0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    const int strip = static_cast<int>(std::floor(c.points[i].x() / 10.0f));
    ASSERT_GE(strip, 0);
    ASSERT_LT(strip, static_cast<int>(tris.size()));
    ASSERT_EQ(static_cast<std::uint32_t>(strip), tri_of[i]);
    count[strip] += 1;
  }
  EXPECT_LT(chi2_against(count, area, n), chi2_critical_001(tris.size() - 1.0))
      << "points per triangle do not follow area";
}

// A grid whose triangles shrink from block to block, so both the counts per block (a multinomial over the blocks)
// and the draws inside each are tested; the source triangle of each point is reported by the sampler.
TEST(MeshSampler, PointsPerTriangleFollowAreaAcrossBlocks) {
  TriangleMesh m;
  const int cols = 100, rows = 64;  // 12,800 triangles: three full blocks and part of a fourth
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) {
      const float y = 0.02f * j + 0.0004f * j * j;  // rows grow taller, so blocks differ in area
      m.vertices.emplace_back(0.01f * i + 0.002f * std::sin(1.3f * j), y, 0.1f * std::sin(0.3f * i));
    }
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (cols + 1) + i);
      m.triangles.push_back({a, a + 1, a + cols + 2});
      m.triangles.push_back({a, a + cols + 2, a + cols + 1});
    }
  ASSERT_GT(m.triangles.size(), 3 * kTriangleBlock);
  const std::size_t n = 1000000;
  std::vector<std::uint32_t> tri_of;
  const PointCloud c = sample_with_sources(m, n, 11, tri_of);
  const auto area = triangle_areas(m, 2, "grid");
  const double smallest = *std::min_element(area.begin(), area.end());
  double total = 0;
  for (double a : area) total += a;
  ASSERT_GT(n * smallest / total, 5.0);  // every cell big enough for the chi-square
  std::vector<double> count(area.size(), 0), block(4, 0), block_area(4, 0);
  for (auto t : tri_of) count[t] += 1, block[t / kTriangleBlock] += 1;
  for (std::size_t t = 0; t < area.size(); ++t) block_area[t / kTriangleBlock] += area[t];
  EXPECT_LT(chi2_against(count, area, n), chi2_critical_001(area.size() - 1.0))
      << "points per triangle do not follow area";
  EXPECT_LT(chi2_against(block, block_area, n), 16.27)  // chi-square, 3 dof, p = 0.001
      << "points per block do not follow area";
  // Each point lies in the triangle it is said to come from.
  for (std::size_t i = 0; i < c.size(); i += 101) {
    const auto& t = m.triangles[tri_of[i]];
    const Eigen::Vector3f a = m.vertices[t[0]], e1 = m.vertices[t[1]] - a, e2 = m.vertices[t[2]] - a;
    const Eigen::Vector3f n = e1.cross(e2);
    const Eigen::Vector3f d = c.points[i] - a;
    EXPECT_LT(std::abs(d.dot(n.normalized())), 1e-5f);
    const float s = d.cross(e2).dot(n) / n.squaredNorm(), r = e1.cross(d).dot(n) / n.squaredNorm();
    EXPECT_GE(s, -1e-4f);
    EXPECT_GE(r, -1e-4f);
    EXPECT_LE(s + r, 1.0f + 1e-4f);
  }
}

TEST(MeshSampler, UniformInsideATriangleChiSquare) {
  // An obtuse triangle cut into 16 congruent sub-triangles: equal areas, so equal expected counts.
  const Eigen::Vector3f a(0, 0, 0), b(3, 0.2f, 0.1f), c(-1, 1, 0.4f);
  TriangleMesh m;
  m.vertices = {a, b, c};
  m.triangles = {{0, 1, 2}};
  SampleOptions o;
  o.count = 160000;
  o.seed = 3;
  const PointCloud pc = sample_mesh(m, o, 2, "triangle");
  const int k = 4;
  std::vector<double> cells(k * k, 0);
  Eigen::Matrix<float, 3, 2> E;
  E << b - a, c - a;
  for (const auto& p : pc.points) {
    const Eigen::Vector2f l = E.colPivHouseholderQr().solve(p - a);
    ASSERT_GE(l.x(), -1e-5f);
    ASSERT_GE(l.y(), -1e-5f);
    ASSERT_LE(l.x() + l.y(), 1.0f + 1e-5f);
    const float fx = std::min(std::max(l.x() * k, 0.0f), k - 1e-4f);
    const float fy = std::min(std::max(l.y() * k, 0.0f), k - 1e-4f);
    const int i = static_cast<int>(fx), j = static_cast<int>(fy);
    if (i + j >= k) continue;  // rounding at the hypotenuse; a handful at most
    const bool upper = (fx - i) + (fy - j) > 1.0f;
    // Row j has 2(k-j)-1 sub-triangles: k-j lower ones then k-j-1 upper ones.
    int idx = 0;
    for (int r = 0; r < j; ++r) idx += 2 * (k - r) - 1;
    idx += upper ? (k - j) + i : i;
    cells[idx] += 1;
  }
  double n = 0;
  for (double v : cells) n += v;
  EXPECT_GT(n, o.count - 10);
  double chi2 = 0;
  for (double v : cells) chi2 += (v - n / cells.size()) * (v - n / cells.size()) / (n / cells.size());
  EXPECT_LT(chi2, chi2_critical_001(cells.size() - 1.0));
}

TEST(MeshSampler, DegenerateTrianglesNeverYieldAPoint) {
  std::vector<std::array<Eigen::Vector2f, 3>> tris;
  for (int i = 0; i < 12; ++i) {
    if (i % 3 == 1) tris.push_back({Eigen::Vector2f(0, 0), Eigen::Vector2f(1, 1), Eigen::Vector2f(2, 2)});  // line
    else if (i % 3 == 2) tris.push_back({Eigen::Vector2f(0.1f, 0.3f), Eigen::Vector2f(0.1f, 0.3f), Eigen::Vector2f(1, 0)});
    else tris.push_back({Eigen::Vector2f(0, 0), Eigen::Vector2f(0.001f, 0), Eigen::Vector2f(0, 0.001f)});  // tiny
  }
  // Collinear in float but not exactly: the residue must still count as no area.
  tris.push_back({Eigen::Vector2f(0.1f, 0.7f), Eigen::Vector2f(0.3f, 2.1f), Eigen::Vector2f(0.7f, 4.9f)});
  const TriangleMesh m = strip_mesh(tris);
  SampleOptions o;
  o.count = 200000;
  std::vector<std::uint32_t> tri_of;
  const PointCloud c = sample_mesh(m, o, 2, "mixed", &tri_of);
  std::vector<int> hits(tris.size(), 0);
  for (const auto& p : c.points) hits[static_cast<int>(std::floor(p.x() / 10.0f))]++;
  for (std::size_t t = 0; t < tris.size(); ++t) {
    if (t % 3 == 0 && t < 12) EXPECT_GT(hits[t], 0) << "triangle " << t;
    else EXPECT_EQ(hits[t], 0) << "degenerate triangle " << t << " got points";
  }
  for (auto t : tri_of) EXPECT_TRUE(t % 3 == 0 && t < 12);

  TriangleMesh flat = strip_mesh({tris[1], tris[2]});
  const auto msg = error_of([&] { sample_mesh(flat, o, 1, "flat.obj"); });
  EXPECT_EQ(msg, "flat.obj: every triangle is degenerate (total area 0)");
}

TEST(MeshSampler, SameSeedSameCloudAtOneAndTwoThreads) {
  TriangleMesh m;
  for (int i = 0; i < 10000; ++i) {  // several blocks, so the threads really share the work
    m.vertices.emplace_back(i * 0.01f, 0, 0);
    m.vertices.emplace_back(i * 0.01f, 1 + 0.001f * i, 0);
    m.vertices.emplace_back(i * 0.01f + 0.01f, 0, 0.3f);
    const auto b = static_cast<std::uint32_t>(3 * i);
    m.triangles.push_back({b, b + 1, b + 2});
  }
  SampleOptions o;
  o.count = 200000;
  o.seed = 42;
  ASSERT_GT(m.triangles.size(), 2 * kTriangleBlock);
  o.normals = SampleNormals::Face;
  const PointCloud one = sample_mesh(m, o, 1, "m");
  const PointCloud two = sample_mesh(m, o, 2, "m");
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(0, std::memcmp(one.points.data(), two.points.data(), one.size() * sizeof(Eigen::Vector3f)));
  EXPECT_EQ(0, std::memcmp(one.normals.data(), two.normals.data(), one.size() * sizeof(Eigen::Vector3f)));
  o.seed = 43;
  const PointCloud other = sample_mesh(m, o, 2, "m");
  EXPECT_NE(0, std::memcmp(one.points.data(), other.points.data(), one.size() * sizeof(Eigen::Vector3f)));
  for (std::size_t i = 0; i < one.size(); i += 997) EXPECT_NEAR(one.normals[i].norm(), 1.0f, 1e-5f);
}

TEST(MeshSampler, DensityAndBadMeshes) {
  EXPECT_EQ(count_for_density(2.5, 1000), 2500u);
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {NAN, 0, 0}};
  m.triangles = {{0, 1, 2}, {0, 1, 3}};
  SampleOptions o;
  o.count = 10;
  EXPECT_EQ(error_of([&] { sample_mesh(m, o, 1, "room.obj"); }), "room.obj: triangle 1 has a non-finite vertex");
  m.triangles = {{0, 1, 7}};
  EXPECT_EQ(error_of([&] { sample_mesh(m, o, 1, "room.obj"); }), "room.obj: triangle 0 refers to vertex 7 of 4");
  m.triangles = {{0, 1, 2}};
  o.normals = SampleNormals::Vertex;
  EXPECT_EQ(error_of([&] { sample_mesh(m, o, 1, "room.obj"); }),
            "room.obj: vertex normals asked for, but the mesh has none");
}

}  // namespace
}  // namespace cellmap::mapping
