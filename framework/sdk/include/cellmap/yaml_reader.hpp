#pragma once
// Reading a user's YAML (and JSON, which yaml-cpp parses too) with errors that point at the offending node:
// every message is "file:line:col: what". The edit reader (occupancy) and the zone reader (zones) use it. Pose,
// cell-description and object files are not read through it yet: robot/src/pose_io.cpp ("file: line N: what", no
// column), sim/src/cell_description.cpp, eval/src/objects.cpp and eval/src/referencing.cpp keep readers of their own.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <set>
#include <string>

#include "cellmap/error.hpp"

namespace cellmap {

struct YamlReader {
  std::string file;

  std::string where(const YAML::Node& n) const;  // "file:line:col"
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const;
  YAML::Node load() const;  // throws a located Error on a syntax error or a missing file
  double real(const YAML::Node& n, const std::string& field) const;
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& field) const;
  std::string str(const YAML::Node& n, const std::string& field) const;
  // Fails on a key of map `n` that is not in `allowed`.
  void only_keys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& what) const;
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const;
};

// Writing such files so that reading them back gives the same values: a string quoted and escaped, a vector in
// the shortest form that parses back to the same doubles.
std::string yaml_quoted(const std::string& s);
std::string yaml_vector(const Eigen::Vector3d& v);

}  // namespace cellmap
