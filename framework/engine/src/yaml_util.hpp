#pragma once
#include <yaml-cpp/yaml.h>

#include <string>

#include "cellmap/error.hpp"

namespace cellmap::engine {

inline Location location(const std::string& file, const YAML::Mark& m) {
  if (m.is_null()) return Location{file, 0, 0};
  return Location{file, m.line + 1, m.column + 1};
}

inline Location location(const std::string& file, const YAML::Node& n) { return location(file, n.Mark()); }

// How a YAML value is named in an error: "'abc'", "a list", "a map".
inline std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Scalar: return "'" + n.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a map";
    default: return "nothing";
  }
}

}  // namespace cellmap::engine
