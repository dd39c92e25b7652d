// The nodes, driven through the SDK's Context the way the engine drives them.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "formats.hpp"
#include "cellmap/testing.hpp"
#include "helpers.hpp"
#include "cloud_stats_node.hpp"
#include "read_cloud_node.hpp"
#include "read_mesh_node.hpp"
#include "read_octomap_node.hpp"
#include "write_cloud_node.hpp"
#include "write_mesh_node.hpp"
#include "write_octomap_node.hpp"

using namespace cellmap;
using namespace iotest;
using cellmap::testing::make_node;
using cellmap::testing::TestContext;

TEST(Nodes, ReadStatsWriteOnARealCloud) {
  const fs::path dir = temp_dir("nodes");
  const auto read = make_node<io::ReadCloudNode>(std::map<std::string, ParamValue>{{"path", pcl_test("table_scene_mug_stereo_textured.pcd").string()}});
  TestContext c1;
  read->run(c1);
  const auto cloud = c1.out(io::ReadCloudNode::kCloud);
  ASSERT_TRUE(cloud);
  EXPECT_EQ(c1.int_metric("points"), static_cast<std::int64_t>(cloud->size()));
  EXPECT_EQ(c1.int_metric("points") + c1.int_metric("nan_dropped"), 307200);
  EXPECT_EQ(std::get<std::string>(c1.metrics.at("format")), "binary_compressed");

  const auto stats = make_node<io::CloudStatsNode>();
  TestContext c2;
  c2.set(io::CloudStatsNode::kCloud, cloud);
  stats->run(c2);
  EXPECT_EQ(c2.outs.at("cloud").get(), cloud.get());  // passed through, not copied
  const auto mn = std::get<std::vector<double>>(c2.metrics.at("bbox_min"));
  const auto mx = std::get<std::vector<double>>(c2.metrics.at("bbox_max"));
  const auto ce = std::get<std::vector<double>>(c2.metrics.at("centroid"));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e30), hi = -lo, sum = Eigen::Vector3d::Zero();
  for (const auto& p : cloud->points) {
    lo = lo.cwiseMin(p.cast<double>());
    hi = hi.cwiseMax(p.cast<double>());
    sum += p.cast<double>();
  }
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(mn[a], lo[a]);
    EXPECT_EQ(mx[a], hi[a]);
    EXPECT_NEAR(ce[a], sum[a] / cloud->size(), 1e-5);
  }
  EXPECT_EQ(c2.int_metric("has_normals"), 0);

  const auto write = make_node<io::WriteCloudNode>(std::map<std::string, ParamValue>{{"path", (dir / "out.ply").string()}, {"encoding", std::string("ascii")}});
  TestContext c3;
  c3.set(io::WriteCloudNode::kCloud, cloud);
  write->run(c3);
  EXPECT_FALSE(fs::exists(dir / "out.ply"));  // staged until the run commits
  c3.commit();
  const auto back = io::read_ply_cloud(dir / "out.ply");
  EXPECT_EQ(back.cloud->points, cloud->points);
  EXPECT_EQ(back.cloud->colors, cloud->colors);
}

TEST(Nodes, EncodingIsNotReadForXyzAndRefusedForPly) {
  try {
    make_node<io::WriteCloudNode>("path: /tmp/a.xyz\nencoding: ascii");
    ADD_FAILURE() << "an encoding for .xyz was accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "io.write_cloud: parameter 'encoding' is set but never read");
  }
  EXPECT_THROW(make_node<io::WriteCloudNode>("path: /tmp/a.ply\nencoding: binary_compressed"), ParamError);
  EXPECT_THROW(make_node<io::WriteCloudNode>("path: /tmp/a.las"), ParamError);
}

TEST(Nodes, MeshAndOctomapNodes) {
  const fs::path dir = temp_dir("nodes2");
  write_bytes(dir / "m.obj", "o a\nv 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\no b\nv 0 0 1\nf 1 2 4\n");
  const auto rm = make_node<io::ReadMeshNode>(std::map<std::string, ParamValue>{{"path", (dir / "m.obj").string()}});
  TestContext c;
  rm->run(c);
  EXPECT_EQ(c.int_metric("triangles"), 2);
  EXPECT_EQ(c.int_metric("groups"), 2);
  EXPECT_NEAR(std::get<double>(c.metrics.at("area_m2")), 2.0 + 1.0, 1e-9);
  const auto wm = make_node<io::WriteMeshNode>(std::map<std::string, ParamValue>{{"path", (dir / "o.stl").string()}, {"encoding", std::string("ascii")}});
  TestContext c2;
  c2.set(io::WriteMeshNode::kMesh, c.out(io::ReadMeshNode::kMesh));
  wm->run(c2);
  c2.commit();
  EXPECT_EQ(io::read_stl(dir / "o.stl").mesh->triangles.size(), 2u);

  auto map = std::make_shared<OccupancyMap>();
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  tree->updateNode(octomap::point3d(0.3f, 0.2f, 0.1f), true);
  map->tree = tree;
  const auto wo = make_node<io::WriteOctomapNode>(std::map<std::string, ParamValue>{{"path", (dir / "m.bt").string()}});
  TestContext c3;
  c3.set(io::WriteOctomapNode::kMap, map);
  wo->run(c3);
  c3.commit();
  const auto ro = make_node<io::ReadOctomapNode>(std::map<std::string, ParamValue>{{"path", (dir / "m.bt").string()}, {"frame", std::string("world")}});
  TestContext c4;
  ro->run(c4);
  const auto back = c4.out(io::ReadOctomapNode::kMap);
  EXPECT_EQ(back->frame, "world");
  EXPECT_EQ(back->tree->size(), tree->size());
}
