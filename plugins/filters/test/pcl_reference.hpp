#pragma once
// PCL runs the tests compare with, kept out of the test bodies.
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

namespace cellmap::filters::test {

// pcl::MovingLeastSquares with its defaults (SIMPLE projection, no upsampling), one thread.
pcl::PointCloud<pcl::PointXYZ> pcl_mls(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, double radius, int order,
                                       pcl::PointIndices* sources);
// pcl::SACSegmentation, SACMODEL_PLANE, RANSAC, optimised coefficients; returns [a b c d], inliers counted.
Eigen::Vector4d pcl_plane(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, double distance, int iterations,
                          std::size_t* inliers);

}  // namespace cellmap::filters::test
