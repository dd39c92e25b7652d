#pragma once
// The PCL test clouds; nodes run through cellmap/testing.hpp's TestContext and make_node.
#include <string>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "cellmap/sdk.hpp"
#include "cellmap/testing.hpp"

namespace cellmap::filters::test {

// A PCL test cloud, NaNs removed, as PCL and as our type. `name` is relative to tests/data/clouds/pcl-test.
struct TestCloud {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl;
  PointCloud ours;
};
TestCloud load_test_cloud(const std::string& name);
std::string data_dir();

}  // namespace cellmap::filters::test
