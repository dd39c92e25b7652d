#include "translate.hpp"

namespace example {

cellmap::PointCloud translate(const cellmap::PointCloud& in, const Eigen::Vector3f& offset) {
  cellmap::PointCloud out = in;
  for (auto& p : out.points) p += offset;
  return out;
}

}  // namespace example
