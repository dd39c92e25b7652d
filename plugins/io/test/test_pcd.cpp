// PCD reader and writer against PCL's own reader and writer, on PCL's test clouds.
#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include <cmath>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

namespace {

bool has_field(const pcl::PCLPointCloud2& c, const std::string& name) {
  for (const auto& f : c.fields)
    if (f.name == name) return true;
  return false;
}

// Our cloud must be PCL's cloud with the non-finite points left out, in the same order, bit for bit.
void expect_same_as_pcl(const fs::path& file, const io::CloudReadResult& ours) {
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(file.string(), blob), 0) << file;
  pcl::PointCloud<pcl::PointXYZ> xyz;
  pcl::fromPCLPointCloud2(blob, xyz);
  std::vector<std::size_t> finite;
  for (std::size_t i = 0; i < xyz.size(); ++i)
    if (std::isfinite(xyz[i].x) && std::isfinite(xyz[i].y) && std::isfinite(xyz[i].z)) finite.push_back(i);
  const PointCloud& c = *ours.cloud;
  ASSERT_EQ(c.size(), finite.size()) << file;
  EXPECT_EQ(ours.nan_dropped, xyz.size() - finite.size()) << file;
  for (std::size_t k = 0; k < finite.size(); ++k) {
    const auto& p = xyz[finite[k]];
    ASSERT_EQ(c.points[k], Eigen::Vector3f(p.x, p.y, p.z)) << file << " point " << k;
  }
  const bool normals = has_field(blob, "normal_x");
  EXPECT_EQ(c.has_normals(), normals) << file;
  if (normals) {
    pcl::PointCloud<pcl::PointNormal> pn;
    pcl::fromPCLPointCloud2(blob, pn);
    for (std::size_t k = 0; k < finite.size(); ++k) {
      const auto& p = pn[finite[k]];
      const Eigen::Vector3f n(p.normal_x, p.normal_y, p.normal_z);
      ASSERT_TRUE(c.normals[k] == n || (n.hasNaN() && c.normals[k].hasNaN())) << file << " normal " << k;
    }
  }
  const bool colors = has_field(blob, "rgb") || has_field(blob, "rgba");
  EXPECT_EQ(c.has_colors(), colors) << file;
  if (colors) {
    pcl::PointCloud<pcl::PointXYZRGBA> pc;
    pcl::fromPCLPointCloud2(blob, pc);
    for (std::size_t k = 0; k < finite.size(); ++k)
      ASSERT_EQ(c.colors[k], pc[finite[k]].rgba & 0xffffffu) << file << " colour " << k;
  }
}

PointCloud sample_cloud(bool normals, bool colors, std::size_t n = 2000) {
  PointCloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const float t = static_cast<float>(i);
    c.points.emplace_back(std::sin(t) * 3.1f, std::cos(t * 0.7f) * 1e-3f, t * 0.013f - 7.0f);
    if (normals) c.normals.push_back(Eigen::Vector3f(std::cos(t), std::sin(t), 0.3f).normalized());
    if (colors) c.colors.push_back(static_cast<std::uint32_t>(i * 2654435761u) & 0xffffffu);
  }
  return c;
}

void expect_equal(const PointCloud& a, const PointCloud& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_EQ(a.colors, b.colors);
}

}  // namespace

TEST(Pcd, EveryPclTestCloudMatchesPcl) {
  int files = 0;
  for (const auto& e : fs::directory_iterator(data_dir() / "clouds" / "pcl-test")) {
    if (e.path().extension() != ".pcd") continue;
    SCOPED_TRACE(e.path().string());
    const auto ours = io::read_pcd(e.path());
    EXPECT_EQ(ours.file_type, "pcd");
    expect_same_as_pcl(e.path(), ours);
    ++files;
  }
  EXPECT_GE(files, 9);
}

TEST(Pcd, OrganizedCompressedCloudsDropTheirNaNs) {
  const auto mug = io::read_pcd(pcl_test("table_scene_mug_stereo_textured.pcd"));
  EXPECT_EQ(mug.encoding, "binary_compressed");
  EXPECT_GT(mug.nan_dropped, 0u);
  EXPECT_EQ(mug.cloud->size() + mug.nan_dropped, 307200u);
  EXPECT_TRUE(mug.cloud->has_colors());
  const auto office = io::read_pcd(pcl_test("office1.pcd"));
  EXPECT_EQ(office.cloud->size() + office.nan_dropped, 307200u);
  EXPECT_TRUE(office.cloud->has_colors());
}

TEST(Pcd, KeepingNaNsIsAnErrorNamingFileAndPoint) {
  io::CloudReadOptions opt;
  opt.drop_nan = false;
  try {
    io::read_pcd(pcl_test("office1.pcd"), opt);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("office1.pcd: point "), std::string::npos) << m;
    EXPECT_NE(m.find("non-finite"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(Pcd, ReadsWhatPclWritesInEveryEncoding) {
  const fs::path dir = temp_dir("pclw");
  pcl::PointCloud<pcl::PointXYZRGBA> mug;
  ASSERT_EQ(pcl::io::loadPCDFile(pcl_test("table_scene_mug_stereo_textured.pcd").string(), mug), 0);
  pcl::PointCloud<pcl::PointNormal> bun;
  ASSERT_EQ(pcl::io::loadPCDFile(pcl_test("bun0.pcd").string(), bun), 0);
  pcl::PCDWriter w;
  for (int enc = 0; enc < 3; ++enc) {
    SCOPED_TRACE(enc);
    const fs::path a = dir / ("mug" + std::to_string(enc) + ".pcd"), b = dir / ("bun" + std::to_string(enc) + ".pcd");
    if (enc == 0) { w.writeASCII(a.string(), mug); w.writeASCII(b.string(), bun); }
    if (enc == 1) { w.writeBinary(a.string(), mug); w.writeBinary(b.string(), bun); }
    if (enc == 2) { w.writeBinaryCompressed(a.string(), mug); w.writeBinaryCompressed(b.string(), bun); }
    const auto ra = io::read_pcd(a), rb = io::read_pcd(b);
    EXPECT_EQ(ra.encoding, enc == 0 ? "ascii" : enc == 1 ? "binary" : "binary_compressed");
    expect_same_as_pcl(a, ra);
    expect_same_as_pcl(b, rb);
  }
}

TEST(Pcd, RoundTripsAndPclReadsWhatWeWrite) {
  const fs::path dir = temp_dir("pcdrt");
  for (bool normals : {false, true})
    for (bool colors : {false, true})
      for (const char* enc : {"ascii", "binary", "binary_compressed"}) {
        SCOPED_TRACE(std::string(enc) + (normals ? " normals" : "") + (colors ? " colours" : ""));
        const PointCloud c = sample_cloud(normals, colors);
        const fs::path p = dir / (std::string(enc) + std::to_string(normals) + std::to_string(colors) + ".pcd");
        io::write_pcd(c, p, enc);
        const auto back = io::read_pcd(p);
        EXPECT_EQ(back.encoding, enc);
        expect_equal(c, *back.cloud);
        expect_same_as_pcl(p, back);
      }
}

TEST(Pcd, EmptyCloudIsRefusedUnlessAllowed) {
  const fs::path dir = temp_dir("pcdempty");
  io::CloudReadOptions allow;
  allow.allow_empty = true;
  for (const char* enc : {"ascii", "binary", "binary_compressed"}) {
    const fs::path p = dir / (std::string(enc) + ".pcd");
    io::write_pcd(PointCloud{}, p, enc);  // an empty cloud can be written (a crop that kept nothing)
    try {
      io::read_pcd(p);
      ADD_FAILURE() << enc << ": an empty PCD was read";
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()), p.string() + ": holds no points: nothing to map") << enc;
    }
    EXPECT_EQ(io::read_pcd(p, allow).cloud->size(), 0u) << enc;
  }
}

TEST(Pcd, OldVersionAndOtherFieldsAreSkippedBySize) {
  // v.5 header without VIEWPOINT, fields of every type and a COUNT 3 field between x and y.
  const fs::path dir = temp_dir("pcdodd");
  const std::string head =
      "# .PCD v.5\nVERSION .5\nFIELDS x pad y z intensity ring\nSIZE 4 2 8 4 1 8\nTYPE F U F F U I\n"
      "COUNT 1 3 1 1 1 1\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA ";
  write_bytes(dir / "a.pcd", head + "ascii\n1.5 1 2 3 2.25 -3.75 255 -9\n-1 0 0 0 1e-3 4 0 7\n");
  const auto a = io::read_pcd(dir / "a.pcd");
  ASSERT_EQ(a.cloud->size(), 2u);
  EXPECT_EQ(a.cloud->points[0], Eigen::Vector3f(1.5f, 2.25f, -3.75f));
  EXPECT_EQ(a.cloud->points[1], Eigen::Vector3f(-1.f, 1e-3f, 4.f));
  std::string bin = head + "binary\n";
  auto put = [&](const void* p, std::size_t n) { bin.append(static_cast<const char*>(p), n); };
  for (int i = 0; i < 2; ++i) {
    const float x = i ? -1.f : 1.5f;
    const std::uint16_t pad[3] = {1, 2, 3};
    const double y = i ? 1e-3 : 2.25;
    const float z = i ? 4.f : -3.75f;
    const std::uint8_t in = 7;
    const std::int64_t ring = -9;
    put(&x, 4); put(pad, 6); put(&y, 8); put(&z, 4); put(&in, 1); put(&ring, 8);
  }
  write_bytes(dir / "b.pcd", bin);
  const auto b = io::read_pcd(dir / "b.pcd");
  ASSERT_EQ(b.cloud->size(), 2u);
  EXPECT_EQ(b.cloud->points[0], Eigen::Vector3f(1.5f, 2.25f, -3.75f));
  EXPECT_EQ(b.cloud->points[1], Eigen::Vector3f(-1.f, 1e-3f, 4.f));
}
