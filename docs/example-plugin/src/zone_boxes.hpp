#pragma once
// The algorithm, apart from the node: reads a zone file and knows nothing of the engine.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace example {

struct ZoneBox {
  std::string name;
  Eigen::Vector3d size;  // x y z, metres
};

// The box zones of a zone file in cellmap's zones format (docs/editor.md), in file order; other shapes are
// skipped. A missing or malformed field is a cellmap::Error naming file:line:col.
std::vector<ZoneBox> read_zone_boxes(const std::string& file);

}  // namespace example
