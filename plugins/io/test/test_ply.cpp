// PLY clouds and meshes against PCL's PLY reader.
#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cstring>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

namespace {

PointCloud sample(bool normals, bool colors) {
  PointCloud c;
  for (int i = 0; i < 500; ++i) {
    c.points.emplace_back(0.1f * i, -0.37f * i, 1e-4f * i * i);
    if (normals) c.normals.push_back(Eigen::Vector3f(1, i, 2).normalized());
    if (colors) c.colors.push_back((i * 7919u) & 0xffffffu);
  }
  return c;
}

}  // namespace

TEST(Ply, CubeMatchesPcl) {
  const fs::path cube = pcl_test("cube.ply");
  pcl::PointCloud<pcl::PointXYZ> ref;
  ASSERT_EQ(pcl::io::loadPLYFile(cube.string(), ref), 0);
  const auto ours = io::read_ply_cloud(cube);
  EXPECT_EQ(ours.encoding, "binary_little_endian");
  ASSERT_EQ(ours.cloud->size(), ref.size());
  for (std::size_t i = 0; i < ref.size(); ++i)
    EXPECT_EQ(ours.cloud->points[i], Eigen::Vector3f(ref[i].x, ref[i].y, ref[i].z));

  pcl::PolygonMesh pm;
  ASSERT_EQ(pcl::io::loadPLYFile(cube.string(), pm), 0);
  const auto mesh = io::read_ply_mesh(cube).mesh;
  EXPECT_EQ(mesh->vertices.size(), 24u);
  ASSERT_EQ(mesh->triangles.size(), pm.polygons.size());
  for (std::size_t i = 0; i < pm.polygons.size(); ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh->triangles[i][k], pm.polygons[i].vertices[k]);
  EXPECT_NEAR(mesh->area(), 24.0, 1e-9);  // a 2 m cube
}

TEST(Ply, CloudRoundTripsAndPclReadsIt) {
  const fs::path dir = temp_dir("plyrt");
  for (bool normals : {false, true})
    for (bool colors : {false, true})
      for (const char* enc : {"binary", "ascii"}) {
        SCOPED_TRACE(std::string(enc) + std::to_string(normals) + std::to_string(colors));
        const PointCloud c = sample(normals, colors);
        const fs::path p = dir / (std::string(enc) + std::to_string(normals) + std::to_string(colors) + ".ply");
        io::write_ply_cloud(c, p, enc);
        const auto back = io::read_ply_cloud(p);
        EXPECT_EQ(back.cloud->points, c.points);
        EXPECT_EQ(back.cloud->normals, c.normals);
        EXPECT_EQ(back.cloud->colors, c.colors);
        pcl::PointCloud<pcl::PointXYZRGBNormal> ref;
        ASSERT_EQ(pcl::io::loadPLYFile(p.string(), ref), 0);
        ASSERT_EQ(ref.size(), c.size());
        for (std::size_t i = 0; i < c.size(); ++i) {
          ASSERT_EQ(Eigen::Vector3f(ref[i].x, ref[i].y, ref[i].z), c.points[i]);
          if (normals) ASSERT_EQ(Eigen::Vector3f(ref[i].normal_x, ref[i].normal_y, ref[i].normal_z), c.normals[i]);
          if (colors) ASSERT_EQ(ref[i].rgba & 0xffffffu, c.colors[i]);
        }
      }
}

TEST(Ply, ReadsBigEndianAndSkipsOtherProperties) {
  // A vertex with a double, a list property in the middle and a uchar tail; a non-vertex element first.
  std::string s =
      "ply\r\nformat binary_big_endian 1.0\r\ncomment hand-made\r\nelement camera 1\r\nproperty float fx\r\n"
      "element vertex 2\r\nproperty double x\r\nproperty list uchar short junk\r\nproperty float y\r\n"
      "property float z\r\nproperty uchar quality\r\nelement face 1\r\nproperty list uchar uint vertex_indices\r\n"
      "end_header\n";
  auto be = [&](const void* p, std::size_t n) {
    const char* c = static_cast<const char*>(p);
    for (std::size_t i = 0; i < n; ++i) s += c[n - 1 - i];
  };
  const float fx = 500.f;
  be(&fx, 4);
  const double xs[2] = {1.25, -8.5};
  const float ys[2] = {2.5f, 0.125f}, zs[2] = {-3.f, 1e-6f};
  for (int i = 0; i < 2; ++i) {
    be(&xs[i], 8);
    s += static_cast<char>(i + 1);
    for (int k = 0; k <= i; ++k) { const std::int16_t j = 7; be(&j, 2); }
    be(&ys[i], 4);
    be(&zs[i], 4);
    s += '\x09';
  }
  s += '\x03';
  for (std::uint32_t v : {0u, 1u, 0u}) be(&v, 4);
  const fs::path p = temp_dir("plybe") / "be.ply";
  write_bytes(p, s);
  const auto r = io::read_ply_cloud(p);
  EXPECT_EQ(r.encoding, "binary_big_endian");
  ASSERT_EQ(r.cloud->size(), 2u);
  EXPECT_EQ(r.cloud->points[0], Eigen::Vector3f(1.25f, 2.5f, -3.f));
  EXPECT_EQ(r.cloud->points[1], Eigen::Vector3f(-8.5f, 0.125f, 1e-6f));
  // PCL's header parser wants one kind of line end: compare on the LF spelling of the same file.
  std::string lf = s;
  for (std::size_t k; (k = lf.find("\r\n")) != std::string::npos && k < lf.find("end_header");) lf.erase(k, 1);
  const fs::path q = p.parent_path() / "be_lf.ply";
  write_bytes(q, lf);
  EXPECT_EQ(io::read_ply_cloud(q).cloud->points, r.cloud->points);
  pcl::PointCloud<pcl::PointXYZ> ref;
  ASSERT_EQ(pcl::io::loadPLYFile(q.string(), ref), 0);
  ASSERT_EQ(ref.size(), 2u);
  // PCL keeps a double x as a float64 field that PointXYZ does not take (x reads 0): compare y and z.
  EXPECT_EQ(ref[1].y, r.cloud->points[1].y());
  EXPECT_EQ(ref[1].z, r.cloud->points[1].z());
}

TEST(Ply, AsciiQuadsAreFanTriangulated) {
  const fs::path p = temp_dir("plyq") / "quad.ply";
  write_bytes(p,
              "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
              "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 1.5 0\n5 0 1 2 4 3\n");
  const auto m = io::read_ply_mesh(p).mesh;
  ASSERT_EQ(m->triangles.size(), 3u);
  EXPECT_EQ(m->triangles[2], (std::array<std::uint32_t, 3>{0, 4, 3}));
  EXPECT_NEAR(m->area(), 1.25, 1e-6);
}
