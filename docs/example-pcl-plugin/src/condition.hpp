#pragma once
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>

namespace example_pcl {

// The points whose `field` ("x", "y" or "z") lies strictly between lo and hi, by pcl::ConditionalRemoval with a
// ConditionAnd of two field comparisons: PCL's own filter, not a copy of it.
pcl::PointCloud<pcl::PointXYZ>::Ptr keep_between(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& in, const std::string& field,
                                                 double lo, double hi);

}  // namespace example_pcl
