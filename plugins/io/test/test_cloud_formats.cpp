// The cloud format table: what the nodes offer and say, and how `format: auto` picks an entry, come from it.
#include <gtest/gtest.h>

#include "cellmap/testing.hpp"
#include "cloud_format.hpp"
#include "helpers.hpp"
#include "read_cloud_node.hpp"
#include "write_cloud_node.hpp"

using namespace cellmap;
using namespace iotest;
using cellmap::testing::make_node;
using cellmap::testing::TestContext;

namespace {
const ParamSpec& param(const NodeSpec& s, const std::string& name) {
  for (const auto& p : s.params)
    if (p.name == name) return p;
  throw std::runtime_error("no parameter " + name);
}
}  // namespace

TEST(CloudFormats, TheNodesOfferAndNameEveryEntry) {
  const NodeSpec read = node_spec<io::ReadCloudNode>(), write = node_spec<io::WriteCloudNode>();
  EXPECT_EQ(param(read, "format").choices,
            (std::vector<std::string>{"auto", "pcd", "ply", "xyz", "obj", "stl", "e57"}));
  EXPECT_EQ(param(write, "format").choices, (std::vector<std::string>{"auto", "pcd", "ply", "xyz"}));
  EXPECT_EQ(param(write, "encoding").choices, (std::vector<std::string>{"binary", "ascii", "binary_compressed"}));
  EXPECT_EQ(read.summary, "Reads a point cloud from PCD, PLY, XYZ, OBJ, STL or E57");
  EXPECT_EQ(write.summary, "Writes a point cloud as PCD, PLY or XYZ");
  for (const auto& f : io::cloud_formats()) EXPECT_NE(read.doc.find(f.reads), std::string::npos) << f.name;
  EXPECT_EQ(param(read, "format").doc,
            "file format; auto: by extension (.txt/.pts/.asc read as xyz), else by the file's first bytes (PCD, PLY, E57)");
  EXPECT_EQ(param(write, "encoding").doc,
            "PCD: binary, ascii or binary_compressed; PLY: binary (little endian) or ascii; not read for XYZ");
}

// An extension no entry has: the file's first bytes choose, and a file they do not tell keeps the old error.
TEST(CloudFormats, AutoSniffsAFileWhoseExtensionNoFormatHas) {
  const fs::path dir = temp_dir("sniff");
  const fs::path pcd = dir / "scan.dat";
  fs::copy_file(pcl_test("bunny.pcd"), pcd);
  const auto r = io::read_cloud_file(pcd, "auto");
  EXPECT_EQ(r.file_type, "pcd");
  EXPECT_EQ(r.cloud->size(), io::read_pcd(pcl_test("bunny.pcd")).cloud->size());
  const fs::path ply = dir / "cube.bin";
  fs::copy_file(pcl_test("cube.ply"), ply);
  EXPECT_EQ(io::read_cloud_file(ply, "auto").file_type, "ply");
  const fs::path e57 = dir / "bunny";
  fs::copy_file(data_dir() / "scans/e57-bunny/bunnyDouble.e57", e57);
  EXPECT_EQ(io::read_cloud_file(e57, "auto").file_type, "e57");
  write_bytes(dir / "x.las", "LASF\x01\x04");
  EXPECT_EQ(thrown_error([&] { io::read_cloud_file(dir / "x.las", "auto"); }),
            (dir / "x.las").string() +
                ": cannot tell the format from the extension '.las' (known: .pcd, .ply, .xyz, .obj, .stl, .e57); set `format`");
}

// The extensions an entry lists hold for writing too: `out.txt` is written as XYZ.
TEST(CloudFormats, WriteTakesEveryExtensionOfItsEntry) {
  const fs::path dir = temp_dir("write_ext");
  auto cloud = std::make_shared<PointCloud>();
  cloud->points = {{1, 2, 3}, {4, 5, 6}};
  const auto node = make_node<io::WriteCloudNode>(std::map<std::string, ParamValue>{{"path", (dir / "out.txt").string()}});
  TestContext ctx;
  ctx.set(io::WriteCloudNode::kCloud, cloud);
  node->run(ctx);
  ctx.commit();
  EXPECT_EQ(read_text(dir / "out.txt"), "1 2 3\n4 5 6\n");
  EXPECT_EQ(thrown_error([&] { make_node<io::WriteCloudNode>(std::map<std::string, ParamValue>{{"path", (dir / "o.e57").string()}}); }),
            "cannot tell the cloud format from 'o.e57' (.pcd, .ply, .xyz); set `format`");
  EXPECT_EQ(thrown_error([] { make_node<io::WriteCloudNode>("path: /tmp/a.ply\nencoding: binary_compressed"); }),
            "PLY has no binary_compressed encoding; use binary or ascii");
}
