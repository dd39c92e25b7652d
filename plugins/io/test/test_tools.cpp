// PCL's command-line tools (pcl-tools) open the files we write.
#include <gtest/gtest.h>

#include <cmath>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

namespace {

PointCloud sample() {
  PointCloud c;
  for (int i = 0; i < 3000; ++i) {
    c.points.emplace_back(std::sin(i * 0.1f), std::cos(i * 0.1f), i * 0.001f);
    c.normals.emplace_back(0.f, 0.f, 1.f);
    c.colors.push_back((i * 40503u) & 0xffffffu);
  }
  return c;
}

bool have(const char* tool) { return run(std::string("command -v ") + tool + " >/dev/null") == 0; }

}  // namespace

TEST(PclTools, Pcd2PlyAndBackOnFilesWeWrote) {
  if (!have("pcl_pcd2ply")) GTEST_SKIP() << "pcl-tools not installed";
  const PointCloud c = sample();
  const fs::path dir = temp_dir("tools");
  // Not ascii: PCL writes ascii rgb as TYPE U (we do the same), and pcl_pcd2ply 1.13 then emits four colour
  // bytes per vertex under a three-uchar header, garbling its own output (it does so on PCL's ascii files too).
  for (const char* enc : {"binary", "binary_compressed"}) {
    SCOPED_TRACE(enc);
    const fs::path pcd = dir / (std::string(enc) + ".pcd"), ply = dir / (std::string(enc) + ".ply");
    io::write_pcd(c, pcd, enc);
    std::string out;
    ASSERT_EQ(run("pcl_pcd2ply " + pcd.string() + " " + ply.string(), &out), 0) << out;
    const auto r = io::read_ply_cloud(ply);
    EXPECT_EQ(r.cloud->points, c.points);
    EXPECT_EQ(r.cloud->normals, c.normals);
  }
  io::write_ply_cloud(c, dir / "ours.ply", "binary");
  std::string out;
  ASSERT_EQ(run("pcl_ply2pcd " + (dir / "ours.ply").string() + " " + (dir / "back.pcd").string(), &out), 0) << out;
  const auto r = io::read_pcd(dir / "back.pcd");
  EXPECT_EQ(r.cloud->points, c.points);
  EXPECT_EQ(r.cloud->colors, c.colors);
}

TEST(PclTools, ConvertAndNanToolsOnFilesWeWrote) {
  if (!have("pcl_convert_pcd_ascii_binary")) GTEST_SKIP() << "pcl-tools not installed";
  const PointCloud c = sample();
  const fs::path dir = temp_dir("tools2");
  io::write_pcd(c, dir / "a.pcd", "ascii");
  std::string out;
  // Mode 2: PCL re-encodes our ascii file as binary_compressed; we read PCL's output.
  ASSERT_EQ(run("pcl_convert_pcd_ascii_binary " + (dir / "a.pcd").string() + " " + (dir / "z.pcd").string() + " 2", &out), 0)
      << out;
  const auto z = io::read_pcd(dir / "z.pcd");
  EXPECT_EQ(z.encoding, "binary_compressed");
  EXPECT_EQ(z.cloud->points, c.points);
  EXPECT_EQ(z.cloud->colors, c.colors);
  // pcl_pcd_convert_NaN_nan rewrites text, so it is meant for ascii files.
  ASSERT_EQ(run("pcl_pcd_convert_NaN_nan " + (dir / "a.pcd").string() + " " + (dir / "n.pcd").string(), &out), 0) << out;
  EXPECT_EQ(io::read_pcd(dir / "n.pcd").cloud->points, c.points);
  io::write_xyz(c, dir / "p.xyz");
  ASSERT_EQ(run("pcl_xyz2pcd " + (dir / "p.xyz").string() + " " + (dir / "x.pcd").string(), &out), 0) << out;
  EXPECT_EQ(io::read_pcd(dir / "x.pcd").cloud->size(), c.size());
}
