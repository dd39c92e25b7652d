// OBJ (HoloLens Device Portal style), STL and PLY meshes.
#include <gtest/gtest.h>
#include <pcl/PolygonMesh.h>
#include <pcl/io/obj_io.h>

#include <cstring>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

namespace {

// Two spatial-mapping objects as the Device Portal writes them, plus every face-corner form.
const char* kHoloObj =
    "# Spatial mapping export\n"
    "o Mesh_0\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vn 0 0 1\nvn 0 0 1\nvn 0 0 1\nvn 0 0 1\n"
    "f 1//1 2//2 3//3\nf 1//1 3//3 4//4\n"
    "o Mesh_1\n"
    "v 0 0 1\nv 2 0 1\nv 2 2 1\nv 0 2 1\n"
    "vt 0 0\nvt 1 0\n"
    "vn 0 0 -1\nvn 0 0 -1\nvn 0 0 -1\nvn 0 0 -1\n"
    "f -4/1/-4 -3/2/-3 -2/2/-2 -1/1/-1\n"     // a quad with negative indices
    "g extra\n"
    "usemtl none\ns off\n"
    "f 5/1 6/2 7\n";

TriangleMesh cube_mesh() {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i) m.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  const std::uint32_t f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                  {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (auto& t : f) m.triangles.push_back({t[0], t[1], t[2]});
  return m;
}

}  // namespace

TEST(Obj, HoloLensExportGroupsNormalsAndNegativeIndices) {
  const fs::path p = temp_dir("obj") / "spatial.obj";
  write_bytes(p, kHoloObj);
  const auto m = io::read_obj(p).mesh;
  EXPECT_EQ(m->vertices.size(), 8u);
  ASSERT_EQ(m->triangles.size(), 5u);
  EXPECT_EQ(m->triangles[2], (std::array<std::uint32_t, 3>{4, 5, 6}));
  EXPECT_EQ(m->triangles[3], (std::array<std::uint32_t, 3>{4, 6, 7}));
  EXPECT_EQ(m->group_names, (std::vector<std::string>{"Mesh_0", "Mesh_1", "extra"}));
  EXPECT_EQ(m->triangle_group, (std::vector<std::uint32_t>{0, 0, 1, 1, 2}));
  ASSERT_EQ(m->vertex_normals.size(), 8u);
  EXPECT_EQ(m->vertex_normals[5], Eigen::Vector3f(0, 0, -1));
  EXPECT_NEAR(m->area(), 1.0 + 4.0 + 2.0, 1e-6);
  // PCL's OBJ reader sees the same vertices.
  pcl::PolygonMesh pm;
  ASSERT_EQ(pcl::io::loadOBJFile(p.string(), pm), 0);
  EXPECT_EQ(pm.cloud.width * pm.cloud.height, 8u);
}

TEST(Obj, RoundTripKeepsGroupsOrderAndNormals) {
  const fs::path dir = temp_dir("objrt");
  write_bytes(dir / "in.obj", kHoloObj);
  const auto a = io::read_obj(dir / "in.obj").mesh;
  io::write_obj(*a, dir / "out.obj");
  const auto b = io::read_obj(dir / "out.obj").mesh;
  EXPECT_EQ(b->vertices, a->vertices);
  EXPECT_EQ(b->triangles, a->triangles);
  EXPECT_EQ(b->vertex_normals, a->vertex_normals);
  EXPECT_EQ(b->group_names, a->group_names);
  EXPECT_EQ(b->triangle_group, a->triangle_group);
}

TEST(Stl, BinaryStartingWithSolidIsReadAsBinaryAndWelded) {
  const TriangleMesh cube = cube_mesh();
  const fs::path dir = temp_dir("stl");
  io::write_stl(cube, dir / "b.stl", "binary");
  // Some exporters begin the 80-byte binary header with "solid": size decides, not the keyword.
  std::string bytes = read_text(dir / "b.stl");
  std::memcpy(bytes.data(), "solid cube exported", 19);
  write_bytes(dir / "solid_header.stl", bytes);
  for (const char* f : {"b.stl", "solid_header.stl"}) {
    const auto r = io::read_stl(dir / f);
    EXPECT_EQ(r.encoding, "binary") << f;
    EXPECT_EQ(r.mesh->vertices.size(), 8u) << f;
    EXPECT_EQ(r.mesh->triangles.size(), 12u) << f;
    EXPECT_NEAR(r.mesh->area(), 6.0, 1e-6) << f;
  }
  io::write_stl(cube, dir / "a.stl", "ascii");
  const auto r = io::read_stl(dir / "a.stl");
  EXPECT_EQ(r.encoding, "ascii");
  EXPECT_EQ(r.mesh->vertices.size(), 8u);
  EXPECT_EQ(r.mesh->triangles.size(), 12u);
  // Welded in first-seen order, so triangles map back onto the same corner positions.
  for (std::size_t i = 0; i < 12; ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(r.mesh->vertices[r.mesh->triangles[i][k]], cube.vertices[cube.triangles[i][k]]);
}

TEST(Stl, SeveralAsciiSolidsBecomeGroups) {
  const fs::path p = temp_dir("stl2") / "two.stl";
  write_bytes(p,
              "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
              "endsolid a\nsolid b\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\n"
              "endloop\nendfacet\nendsolid b\n");
  const auto m = io::read_stl(p).mesh;
  EXPECT_EQ(m->vertices.size(), 4u);
  EXPECT_EQ(m->group_names, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(m->triangle_group, (std::vector<std::uint32_t>{0, 1}));
}

TEST(Mesh, EveryWriterRoundTrips) {
  TriangleMesh m = cube_mesh();
  for (auto& v : m.vertices) m.vertex_normals.push_back(v.normalized());
  m.vertex_normals[0] = Eigen::Vector3f::UnitZ();
  const fs::path dir = temp_dir("meshrt");
  struct Case { const char* file; const char* enc; bool normals; };
  for (const Case& c : {Case{"m.obj", "ascii", true}, Case{"b.ply", "binary", true}, Case{"a.ply", "ascii", true},
                        Case{"b.stl", "binary", false}, Case{"a.stl", "ascii", false}}) {
    SCOPED_TRACE(c.file);
    io::write_mesh_file(m, dir / c.file, "auto", c.enc);
    const auto r = io::read_mesh_file(dir / c.file, "auto");
    if (c.normals) {
      EXPECT_EQ(r.mesh->vertices, m.vertices);
      EXPECT_EQ(r.mesh->triangles, m.triangles);
      EXPECT_EQ(r.mesh->vertex_normals, m.vertex_normals);
    } else {
      // STL stores corners, not indices: welding renumbers vertices in first-seen order.
      ASSERT_EQ(r.mesh->vertices.size(), m.vertices.size());
      ASSERT_EQ(r.mesh->triangles.size(), m.triangles.size());
      for (std::size_t i = 0; i < m.triangles.size(); ++i)
        for (int k = 0; k < 3; ++k)
          EXPECT_EQ(r.mesh->vertices[r.mesh->triangles[i][k]], m.vertices[m.triangles[i][k]]);
    }
  }
}

TEST(Mesh, MeshFilesReadAsClouds) {
  const fs::path dir = temp_dir("meshcloud");
  io::write_stl(cube_mesh(), dir / "c.stl", "binary");
  EXPECT_EQ(io::read_cloud_file(dir / "c.stl", "auto").cloud->size(), 8u);
  write_bytes(dir / "h.obj", kHoloObj);
  const auto r = io::read_cloud_file(dir / "h.obj", "auto");
  EXPECT_EQ(r.cloud->size(), 8u);
  EXPECT_TRUE(r.cloud->has_normals());
}
