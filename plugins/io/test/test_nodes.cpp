// The nodes, driven through the SDK's Context the way the engine drives them.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "formats.hpp"
#include "helpers.hpp"
#include "nodes.hpp"

using namespace cellmap;
using namespace iotest;

TEST(Nodes, ReadStatsWriteOnARealCloud) {
  const fs::path dir = temp_dir("nodes");
  NodeParams rp(io::ReadCloud::spec(), {{"path", pcl_test("table_scene_mug_stereo_textured.pcd").string()}});
  io::ReadCloud read(rp.params);
  EXPECT_TRUE(rp.params.unread().empty());
  TestContext c1;
  read.run(c1);
  const auto cloud = c1.output_as<PointCloud>("cloud");
  ASSERT_TRUE(cloud);
  EXPECT_EQ(c1.int_metric("points"), static_cast<std::int64_t>(cloud->size()));
  EXPECT_EQ(c1.int_metric("points") + c1.int_metric("nan_dropped"), 307200);
  EXPECT_EQ(std::get<std::string>(c1.metrics.at("format")), "binary_compressed");

  NodeParams sp(io::CloudStatsNode::spec(), {});
  io::CloudStatsNode stats(sp.params);
  TestContext c2;
  c2.in["cloud"] = cloud;
  stats.run(c2);
  EXPECT_EQ(c2.out.at("cloud").get(), cloud.get());  // passed through, not copied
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

  NodeParams wp(io::WriteCloud::spec(), {{"path", (dir / "out.ply").string()}, {"encoding", std::string("ascii")}});
  io::WriteCloud write(wp.params);
  EXPECT_TRUE(wp.params.unread().empty());
  TestContext c3;
  c3.in["cloud"] = cloud;
  write.run(c3);
  EXPECT_FALSE(fs::exists(dir / "out.ply"));  // staged until the run commits
  c3.commit();
  const auto back = io::read_ply_cloud(dir / "out.ply");
  EXPECT_EQ(back.cloud->points, cloud->points);
  EXPECT_EQ(back.cloud->colors, cloud->colors);
}

TEST(Nodes, EncodingIsNotReadForXyzAndRefusedForPly) {
  NodeParams xp(io::WriteCloud::spec(), {{"path", std::string("/tmp/a.xyz")}, {"encoding", std::string("ascii")}});
  io::WriteCloud w(xp.params);
  EXPECT_EQ(xp.params.unread(), std::vector<std::string>{"encoding"});
  NodeParams pp(io::WriteCloud::spec(),
                {{"path", std::string("/tmp/a.ply")}, {"encoding", std::string("binary_compressed")}});
  EXPECT_THROW(io::WriteCloud{pp.params}, ParamError);
  NodeParams bad(io::WriteCloud::spec(), {{"path", std::string("/tmp/a.las")}});
  EXPECT_THROW(io::WriteCloud{bad.params}, ParamError);
}

TEST(Nodes, MeshAndOctomapNodes) {
  const fs::path dir = temp_dir("nodes2");
  write_bytes(dir / "m.obj", "o a\nv 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\no b\nv 0 0 1\nf 1 2 4\n");
  NodeParams rp(io::ReadMesh::spec(), {{"path", (dir / "m.obj").string()}});
  io::ReadMesh rm(rp.params);
  TestContext c;
  rm.run(c);
  EXPECT_EQ(c.int_metric("triangles"), 2);
  EXPECT_EQ(c.int_metric("groups"), 2);
  EXPECT_NEAR(std::get<double>(c.metrics.at("area_m2")), 2.0 + 1.0, 1e-9);
  NodeParams wp(io::WriteMesh::spec(), {{"path", (dir / "o.stl").string()}, {"encoding", std::string("ascii")}});
  io::WriteMesh wm(wp.params);
  TestContext c2;
  c2.in["mesh"] = c.out.at("mesh");
  wm.run(c2);
  c2.commit();
  EXPECT_EQ(io::read_stl(dir / "o.stl").mesh->triangles.size(), 2u);

  auto map = std::make_shared<OccupancyMap>();
  auto tree = std::make_shared<octomap::OcTree>(0.1);
  tree->updateNode(octomap::point3d(0.3f, 0.2f, 0.1f), true);
  map->tree = tree;
  NodeParams op(io::WriteOctomap::spec(), {{"path", (dir / "m.bt").string()}});
  io::WriteOctomap wo(op.params);
  TestContext c3;
  c3.in["map"] = map;
  wo.run(c3);
  c3.commit();
  NodeParams ip(io::ReadOctomap::spec(), {{"path", (dir / "m.bt").string()}, {"frame", std::string("world")}});
  io::ReadOctomap ro(ip.params);
  TestContext c4;
  ro.run(c4);
  const auto back = c4.output_as<OccupancyMap>("map");
  EXPECT_EQ(back->frame, "world");
  EXPECT_EQ(back->tree->size(), tree->size());
}
