#pragma once
// What a fixture expects of a figure (a metric, a file's point count, a key in a written file), read once and
// checked strictly: an unknown key or comparator is an error at its line, so a typo cannot turn a check into
// nothing, and a numeric bound must say what was measured and lie near it, so a check cannot be too loose to fail.
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace cellmap::engine::fixture {

struct Bound {
  std::string where;  // "file:line:col" of the expectation, for every message about it
  std::optional<std::string> equals_text;
  std::optional<double> equals, min, max, near, tol, measured, spread;
};

// Reads `{equals | min/max | near/tol, measured, spread}`; problems are appended as located lines.
Bound read_bound(const std::string& file, const YAML::Node& n, const std::string& what, std::vector<std::string>& errors);

// "" when the value meets the bound, else why not ("points = 12 is above 10").
std::string check(const std::string& name, const Bound& b, const nlohmann::json& value);

// "" when every numeric bound lies within the margin of what was measured: 25% of the measured value, or twice the
// run-to-run spread the fixture states, whichever is larger. Else why the bound is too loose to catch a change.
std::string loose(const std::string& name, const Bound& b);

// Reads and checks a whole fixture file's keys (graph, command, set, expect and everything under expect).
// Returns the located problems; an empty list means the fixture may run.
std::vector<std::string> validate(const std::string& file, const YAML::Node& fixture);

// The figures `files:` can ask of a written file: "points" (PCD, PLY), "leaves" and "voxels" (occupied, of a .bt
// or .ot), or a key path into a YAML or JSON file ("base.frame"). Empty when the file does not hold it, with why.
nlohmann::json file_figure(const std::string& path, const std::string& figure, std::string& why);

}  // namespace cellmap::engine::fixture
