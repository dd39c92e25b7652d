#include <gtest/gtest.h>

#include "formats.hpp"
#include "helpers.hpp"

using namespace cellmap;
using namespace iotest;

TEST(Xyz, ReadsColumnsAndIgnoresExtras) {
  const fs::path p = temp_dir("xyz") / "a.xyz";
  write_bytes(p, "# comment\n1 2 3\n\n4.5,5.5,6.5,99\n-1e-3\t2e3  3 0.5 0.5 0.5\r\n");
  const auto r = io::read_cloud_file(p, "auto");
  EXPECT_EQ(r.file_type, "xyz");
  ASSERT_EQ(r.cloud->size(), 3u);
  EXPECT_EQ(r.cloud->points[1], Eigen::Vector3f(4.5f, 5.5f, 6.5f));
  EXPECT_EQ(r.cloud->points[2], Eigen::Vector3f(-1e-3f, 2e3f, 3.f));
}

TEST(Xyz, RoundTripsExactly) {
  PointCloud c;
  for (int i = 0; i < 1000; ++i) c.points.emplace_back(i * 0.1f, 1.f / (i + 1), -3e-7f * i);
  const fs::path p = temp_dir("xyzrt") / "b.xyz";
  io::write_xyz(c, p);
  EXPECT_EQ(io::read_xyz(p).cloud->points, c.points);
}

TEST(Xyz, ShortLineNamesFileAndLine) {
  const fs::path p = temp_dir("xyzbad") / "bad.xyz";
  write_bytes(p, "1 2 3\n4 5\n");
  try {
    io::read_xyz(p);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), p.string() + ": line 2: expected x y z, got 2 values");
  }
}
