#pragma once
// Reading a user's YAML (and JSON, which yaml-cpp parses too) with errors that point at the offending node:
// every message is "file:line:col: what". Every file people write is read through it: edits (occupancy), zones
// (zones), cell descriptions (sim), ground-truth objects (eval) and poses (cellmap/kit/pose_yaml.hpp, for
// robot.seed and eval.referencing).
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>

#include "cellmap/error.hpp"

namespace cellmap {

struct YamlReader {
  std::string file;

  std::string where(const YAML::Node& n) const;  // "file:line:col"
  [[noreturn]] void fail(const YAML::Node& n, const std::string& msg) const;
  YAML::Node load() const;  // throws a located Error on a syntax error or a missing file
  YAML::Node parse(const std::string& text) const;  // the same for text already read
  // Both refuse a text that expands beyond the alias budget (cellmap/yaml_budget.hpp) at the alias's place.
  void check_budget(const std::string& text) const;
  double real(const YAML::Node& n, const std::string& field) const;
  Eigen::Vector3d vec3(const YAML::Node& n, const std::string& field) const;
  std::string str(const YAML::Node& n, const std::string& field) const;
  // Fails on a key of map `n` that is not in `allowed`.
  void only_keys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& what) const;
  YAML::Node required(const YAML::Node& map, const std::string& key, const std::string& what) const;

  // Bounded values of map[key], named "what.key" in errors; `def` when the key is absent (else it is required).
  double real_in(const YAML::Node& n, const std::string& field, double lo, double hi) const;
  double real_at(const YAML::Node& map, const std::string& key, const std::string& what, double lo, double hi,
                 std::optional<double> def = std::nullopt) const;
  Eigen::VectorXd reals_at(const YAML::Node& map, const std::string& key, const std::string& what, int len,
                           double lo, double hi, std::optional<Eigen::VectorXd> def = std::nullopt) const;
  std::string str_at(const YAML::Node& map, const std::string& key, const std::string& what,
                     std::optional<std::string> def = std::nullopt) const;
};

// Writing such files so that reading them back gives the same values: a string quoted and escaped, a vector in
// the shortest form that parses back to the same doubles.
std::string yaml_quoted(const std::string& s);
std::string yaml_vector(const Eigen::Vector3d& v);

}  // namespace cellmap
