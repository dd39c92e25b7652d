// The SDK's optional PCL bridge (cellmap/pcl.hpp), tested here because the filters tests already link PCL.
#include <gtest/gtest.h>

#include <limits>

#include "cellmap/pcl.hpp"

using namespace cellmap;

TEST(PclBridge, PointsAndNormalsSurviveTheRoundTrip) {
  PointCloud c;
  c.frame = "base_link";
  c.points = {{1, 2, 3}, {-4, 5.5f, 0}};
  c.normals = {{0, 0, 1}, {1, 0, 0}};
  const auto xyz = to_pcl_xyz(c);
  ASSERT_EQ(xyz->size(), 2u);
  EXPECT_EQ(xyz->width, 2u);
  EXPECT_EQ(xyz->height, 1u);
  EXPECT_EQ((*xyz)[1].y, 5.5f);
  const auto pn = to_pcl_normals(c);
  EXPECT_EQ((*pn)[0].normal_z, 1.0f);
  const PointCloud back = from_pcl(*pn, c.frame);
  EXPECT_EQ(back.points, c.points);
  EXPECT_EQ(back.normals, c.normals);
  EXPECT_EQ(back.frame, "base_link");
  EXPECT_EQ(from_pcl(*xyz, "map").points, c.points);
  EXPECT_FALSE(from_pcl(*xyz, "map").has_normals());
}

TEST(PclBridge, AnOrganisedCloudsHolesAreLeftOutAndCounted) {
  pcl::PointCloud<pcl::PointXYZ> organised(2, 2);
  organised(0, 0) = {1, 1, 1};
  organised(1, 0).x = std::numeric_limits<float>::quiet_NaN();
  organised(0, 1) = {2, 2, 2};
  organised(1, 1).z = std::numeric_limits<float>::infinity();
  std::size_t dropped = 0;
  const PointCloud c = from_pcl(organised, "map", &dropped);
  EXPECT_EQ(c.size(), 2u);
  EXPECT_EQ(dropped, 2u);
}

TEST(PclBridge, NormalsAskedOfACloudWithoutThemIsAnError) {
  PointCloud c;
  c.points = {{0, 0, 0}};
  try {
    to_pcl_normals(c, "input 'cloud'");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), "input 'cloud': has no normals (give it normals, e.g. mapping.mesh_sampler normals: face)");
  }
}
