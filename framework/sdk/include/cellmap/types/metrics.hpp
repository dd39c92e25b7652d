#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "cellmap/data.hpp"

namespace cellmap {

using MetricValue = std::variant<double, std::int64_t, std::string, std::vector<double>>;

// Named figures that one node hands to another (a node's own figures go to the report through Context::metric).
struct MetricReport final : Data {
  CELLMAP_DATA_TYPE("metrics")

  std::vector<std::pair<std::string, MetricValue>> values;

  std::string summary() const override;
};

}  // namespace cellmap
