#pragma once
// The algorithm, apart from the node: it knows the cloud type and nothing of the engine, so a test can call it alone.
#include "cellmap/types.hpp"

namespace example {

// The cloud with every point moved by `offset`; normals unchanged.
cellmap::PointCloud translate(const cellmap::PointCloud& in, const Eigen::Vector3f& offset);

}  // namespace example
