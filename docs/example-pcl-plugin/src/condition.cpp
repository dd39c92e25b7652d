#include "condition.hpp"

#include <pcl/filters/conditional_removal.h>

namespace example_pcl {

pcl::PointCloud<pcl::PointXYZ>::Ptr keep_between(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& in, const std::string& field,
                                                 double lo, double hi) {
  using Compare = pcl::FieldComparison<pcl::PointXYZ>;
  auto cond = pcl::make_shared<pcl::ConditionAnd<pcl::PointXYZ>>();
  cond->addComparison(pcl::make_shared<const Compare>(field, pcl::ComparisonOps::GT, lo));
  cond->addComparison(pcl::make_shared<const Compare>(field, pcl::ComparisonOps::LT, hi));
  pcl::ConditionalRemoval<pcl::PointXYZ> filter;
  filter.setCondition(cond);
  filter.setInputCloud(in);
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  filter.filter(*out);
  return out;
}

}  // namespace example_pcl
