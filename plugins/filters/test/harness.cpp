#include "harness.hpp"

#include <cstdlib>

#include <pcl/filters/filter.h>
#include <pcl/io/pcd_io.h>

namespace cellmap::filters::test {

std::string data_dir() {
  const char* src = std::getenv("CELLMAP_SOURCE_DIR");
  return std::string(src ? src : ".") + "/tests/data/clouds/pcl-test/";
}

TestCloud load_test_cloud(const std::string& name) {
  pcl::PointCloud<pcl::PointXYZ> raw;
  if (pcl::io::loadPCDFile(data_dir() + name, raw) != 0) throw Error("cannot read " + data_dir() + name);
  TestCloud t;
  t.pcl.reset(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::Indices kept;
  pcl::removeNaNFromPointCloud(raw, *t.pcl, kept);
  for (const auto& p : t.pcl->points) t.ours.points.emplace_back(p.x, p.y, p.z);
  return t;
}

}  // namespace cellmap::filters::test
