#include "pcl_reference.hpp"

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/sac_segmentation.h>
#include <pcl/surface/mls.h>

namespace cellmap::filters::test {

pcl::PointCloud<pcl::PointXYZ> pcl_mls(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, double radius, int order,
                                       pcl::PointIndices* sources) {
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(in);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(order);
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  if (sources) *sources = *mls.getCorrespondingIndices();
  return out;
}

Eigen::Vector4d pcl_plane(const pcl::PointCloud<pcl::PointXYZ>::Ptr& in, double distance, int iterations,
                          std::size_t* inliers) {
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(distance);
  seg.setMaxIterations(iterations);
  seg.setInputCloud(in);
  pcl::PointIndices idx;
  pcl::ModelCoefficients c;
  seg.segment(idx, c);
  if (inliers) *inliers = idx.indices.size();
  if (c.values.size() != 4) return Eigen::Vector4d::Zero();
  return Eigen::Vector4d(c.values[0], c.values[1], c.values[2], c.values[3]);
}

}  // namespace cellmap::filters::test
