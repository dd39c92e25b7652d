#include "fixture_expect.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <octomap/AbstractOcTree.h>
#include <octomap/OcTree.h>
#include <sstream>

#include "suggest.hpp"
#include "yaml_util.hpp"

namespace cellmap::engine::fixture {

namespace {

using Keys = std::vector<std::string>;

const Keys kTopKeys = {"graph", "command", "set", "expect"};
const Keys kExpectKeys = {"exit", "error", "error_contains", "stderr_contains", "nothing_written", "files", "metrics"};
const Keys kBoundKeys = {"equals", "min", "max", "near", "tol", "measured", "spread"};
const Keys kFileKeys = {"path", "points", "leaves", "voxels", "contains", "keys"};
const Keys kCommands = {"run", "validate"};

std::string at(const std::string& file, const YAML::Node& n) { return location(file, n).str(); }

// Every key of a map must be one of `allowed`; the message names the nearest allowed key.
void known_keys(const std::string& file, const YAML::Node& map, const Keys& allowed, const std::string& what,
                std::vector<std::string>& errors) {
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    errors.push_back(fmt::format("{}: error: unknown key '{}' in {}{} (known: {})", at(file, kv.first), key, what,
                                 did_you_mean(key, allowed), list));
  }
}

std::optional<double> number(const std::string& file, const YAML::Node& n, const std::string& what,
                             std::vector<std::string>& errors) {
  if (!n) return std::nullopt;
  double v = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
    errors.push_back(fmt::format("{}: error: {} must be a finite number, got {}", at(file, n), what, describe(n)));
    return std::nullopt;
  }
  return v;
}

// A dotted path into a parsed YAML or JSON file: "base.frame", "zones.0.name". Keys may hold dots themselves (a run
// report's "read.points"), so at each level the longest run of parts that is a key is taken.
nlohmann::json lookup(const nlohmann::json& doc, const std::string& dotted, std::string& why) {
  std::vector<std::string> parts;
  std::istringstream in(dotted);
  for (std::string part; std::getline(in, part, '.');) parts.push_back(part);
  const nlohmann::json* cur = &doc;
  for (size_t i = 0; i < parts.size();) {
    size_t next = i;
    if (cur->is_object()) {
      for (size_t j = parts.size(); j > i && next == i; --j) {
        std::string key = parts[i];
        for (size_t k = i + 1; k < j; ++k) key += "." + parts[k];
        if (cur->contains(key)) { cur = &(*cur)[key]; next = j; }
      }
    } else if (cur->is_array() && !parts[i].empty() && parts[i].size() < 10 &&
               std::all_of(parts[i].begin(), parts[i].end(), ::isdigit) && std::stoul(parts[i]) < cur->size()) {
      cur = &(*cur)[std::stoul(parts[i])];
      next = i + 1;
    }
    if (next == i) {
      why = fmt::format("has no '{}' (at '{}')", dotted, parts[i]);
      return {};
    }
    i = next;
  }
  return *cur;
}

nlohmann::json to_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : n) o[kv.first.Scalar()] = to_json(kv.second);
      return o;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : n) a.push_back(to_json(e));
      return a;
    }
    case YAML::NodeType::Scalar: {
      double v = 0;
      if (YAML::convert<double>::decode(n, v) && n.Tag() != "!") return v;
      return n.Scalar();
    }
    default: return nullptr;
  }
}

// A cloud file's point count from its header: PCD's POINTS line, PLY's vertex element.
std::optional<double> header_points(const std::string& path, std::string& why) {
  std::ifstream in(path, std::ios::binary);
  const bool ply = path.size() > 4 && path.compare(path.size() - 4, 4, ".ply") == 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (!ply && word == "POINTS") {
      double n = 0;
      if (ls >> n) return n;
    }
    if (ply && word == "element") {
      std::string kind;
      double n = 0;
      if (ls >> kind >> n && kind == "vertex") return n;
    }
    if ((!ply && word == "DATA") || (ply && word == "end_header")) break;
  }
  why = ply ? "has no 'element vertex' line in its header" : "has no POINTS line in its header";
  return std::nullopt;
}

// Occupied leaves as OctoMap stores them, and the finest-resolution voxels they cover (the same for any pruning).
std::optional<double> octree_count(const std::string& path, bool voxels, std::string& why) {
  std::unique_ptr<octomap::OcTree> tree;
  if (path.size() > 3 && path.compare(path.size() - 3, 3, ".bt") == 0) {
    tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path)) tree.reset();
  } else {
    tree.reset(dynamic_cast<octomap::OcTree*>(octomap::AbstractOcTree::read(path)));
  }
  if (!tree) {
    why = "is not an OcTree that liboctomap reads";
    return std::nullopt;
  }
  const unsigned depth = tree->getTreeDepth();
  double n = 0;
  for (auto it = tree->begin_leafs(), end = tree->end_leafs(); it != end; ++it)
    if (tree->isNodeOccupied(*it)) n += voxels ? std::ldexp(1.0, 3 * static_cast<int>(depth - it.getDepth())) : 1.0;
  return n;
}

}  // namespace

Bound read_bound(const std::string& file, const YAML::Node& n, const std::string& what,
                 std::vector<std::string>& errors) {
  Bound b;
  b.where = at(file, n);
  if (!n.IsMap() || n.size() == 0) {
    errors.push_back(fmt::format("{}: error: the expectation for {} must be a map of equals, min/max or near/tol, got {}",
                                 b.where, what, describe(n)));
    return b;
  }
  const size_t before = errors.size();
  known_keys(file, n, kBoundKeys, "the expectation for " + what, errors);
  // A misspelled key explains whatever else looks wrong with this expectation: say only that.
  if (errors.size() > before) return b;
  if (auto eq = n["equals"]) {
    double v = 0;
    if (eq.IsScalar() && YAML::convert<double>::decode(eq, v)) b.equals = v;
    else if (eq.IsScalar()) b.equals_text = eq.Scalar();
    else errors.push_back(fmt::format("{}: error: equals for {} must be a number or a string, got {}", at(file, eq), what, describe(eq)));
  }
  b.min = number(file, n["min"], "min", errors);
  b.max = number(file, n["max"], "max", errors);
  b.near = number(file, n["near"], "near", errors);
  b.tol = number(file, n["tol"], "tol", errors);
  b.measured = number(file, n["measured"], "measured", errors);
  b.spread = number(file, n["spread"], "spread", errors);
  const bool has_eq = b.equals || b.equals_text;
  if (b.tol && !b.near) errors.push_back(fmt::format("{}: error: tol for {} without near", b.where, what));
  if (b.tol && *b.tol < 0) errors.push_back(fmt::format("{}: error: tol for {} is negative", b.where, what));
  if (has_eq && (b.min || b.max || b.near))
    errors.push_back(fmt::format("{}: error: equals for {} cannot be combined with min, max or near", b.where, what));
  if (!has_eq && !b.min && !b.max && !b.near)
    errors.push_back(fmt::format("{}: error: the expectation for {} compares nothing (give equals, min, max or near)", b.where, what));
  if (b.min && b.max && *b.min > *b.max)
    errors.push_back(fmt::format("{}: error: min {} is above max {} for {}", b.where, *b.min, *b.max, what));
  if ((b.min || b.max) && !b.measured)
    errors.push_back(fmt::format("{}: error: the bounds for {} need 'measured' (the value the code gave when they were set)", b.where, what));
  if (b.spread && *b.spread < 0) errors.push_back(fmt::format("{}: error: spread for {} is negative", b.where, what));
  if ((b.measured || b.spread) && !b.min && !b.max)
    errors.push_back(fmt::format("{}: error: measured and spread for {} go with min or max", b.where, what));
  if (errors.size() == before) {
    const std::string why = loose(what, b);
    if (!why.empty()) errors.push_back(fmt::format("{}: error: {}", b.where, why));
  }
  return b;
}

std::string check(const std::string& name, const Bound& b, const nlohmann::json& v) {
  if (b.equals_text) {
    const std::string have = v.is_string() ? v.get<std::string>() : v.dump();
    return have == *b.equals_text ? "" : fmt::format("{} = '{}', expected '{}'", name, have, *b.equals_text);
  }
  if (!v.is_number()) return fmt::format("{} = {} is not a number", name, v.dump());
  const double x = v.get<double>();
  if (b.equals && x != *b.equals) return fmt::format("{} = {}, expected {}", name, x, *b.equals);
  if (b.near && std::abs(x - *b.near) > b.tol.value_or(0.0))
    return fmt::format("{} = {}, expected {} ± {}", name, x, *b.near, b.tol.value_or(0.0));
  if (b.min && x < *b.min) return fmt::format("{} = {} is below {} (measured {})", name, x, *b.min, *b.measured);
  if (b.max && x > *b.max) return fmt::format("{} = {} is above {} (measured {})", name, x, *b.max, *b.measured);
  return "";
}

std::string loose(const std::string& name, const Bound& b) {
  const auto margin = [&](double centre) { return std::max(0.25 * std::abs(centre), 2.0 * b.spread.value_or(0.0)); };
  if (b.near && b.tol && *b.tol > margin(*b.near) * (1 + 1e-9))
    return fmt::format("tol {} for {} is looser than 25% of {}", *b.tol, name, *b.near);
  if (!b.measured) return "";
  const double m = *b.measured, allowed = margin(m) * (1 + 1e-9);
  for (const auto& [label, bound] : {std::pair{"min", b.min}, std::pair{"max", b.max}}) {
    if (!bound) continue;
    if (std::abs(*bound - m) > allowed)
      return fmt::format("{} {} for {} is {} from the measured {}, more than its margin {} (25% of the value, or "
                         "twice a stated spread)", label, *bound, name, std::abs(*bound - m), m, margin(m));
  }
  if ((b.min && m < *b.min) || (b.max && m > *b.max))
    return fmt::format("the measured {} for {} lies outside its own bounds", m, name);
  return "";
}

std::vector<std::string> validate(const std::string& file, const YAML::Node& f) {
  std::vector<std::string> errors;
  if (!f.IsMap()) return {fmt::format("{}: error: a fixture is a map with graph and expect", at(file, f))};
  known_keys(file, f, kTopKeys, "the fixture", errors);
  if (!f["graph"] || !f["graph"].IsScalar()) errors.push_back(fmt::format("{}: error: the fixture has no 'graph' file", at(file, f)));
  if (auto c = f["command"]; c && (!c.IsScalar() || std::find(kCommands.begin(), kCommands.end(), c.Scalar()) == kCommands.end()))
    errors.push_back(fmt::format("{}: error: command must be run or validate, got {}", at(file, c), describe(c)));
  if (auto s = f["set"]; s && !s.IsMap()) errors.push_back(fmt::format("{}: error: set must be a map of parameters", at(file, s)));
  const YAML::Node expect = f["expect"];
  if (!expect) return errors;
  if (!expect.IsMap()) {
    errors.push_back(fmt::format("{}: error: expect must be a map", at(file, expect)));
    return errors;
  }
  known_keys(file, expect, kExpectKeys, "expect", errors);
  if (auto e = expect["exit"]; e) {
    int code = 0;
    if (!e.IsScalar() || !YAML::convert<int>::decode(e, code))
      errors.push_back(fmt::format("{}: error: exit must be a whole number, got {}", at(file, e), describe(e)));
  }
  if (auto e = expect["nothing_written"]; e) {
    bool yes = false;
    if (!e.IsScalar() || !YAML::convert<bool>::decode(e, yes))
      errors.push_back(fmt::format("{}: error: nothing_written must be true or false, got {}", at(file, e), describe(e)));
  }
  for (const char* key : {"error", "error_contains"})
    if (auto e = expect[key]; e && !e.IsScalar())
      errors.push_back(fmt::format("{}: error: {} must be one line of text", at(file, e), key));
  if (auto list = expect["stderr_contains"]; list && !list.IsSequence())
    errors.push_back(fmt::format("{}: error: stderr_contains must be a list of text", at(file, list)));
  if (auto metrics = expect["metrics"]) {
    if (!metrics.IsMap()) errors.push_back(fmt::format("{}: error: metrics must be a map of metric -> expectation", at(file, metrics)));
    else for (const auto& kv : metrics) read_bound(file, kv.second, "metric '" + kv.first.Scalar() + "'", errors);
  }
  if (auto files = expect["files"]) {
    if (!files.IsSequence()) {
      errors.push_back(fmt::format("{}: error: files must be a list of names or of maps with path", at(file, files)));
      return errors;
    }
    for (const auto& entry : files) {
      if (entry.IsScalar()) continue;
      if (!entry.IsMap() || !entry["path"] || !entry["path"].IsScalar()) {
        errors.push_back(fmt::format("{}: error: a files entry is a name or a map with path", at(file, entry)));
        continue;
      }
      known_keys(file, entry, kFileKeys, "a files entry", errors);
      const std::string p = entry["path"].Scalar();
      for (const char* fig : {"points", "leaves", "voxels"})
        if (auto b = entry[fig]) read_bound(file, b, fmt::format("{} of {}", fig, p), errors);
      if (auto c = entry["contains"]; c && !c.IsSequence())
        errors.push_back(fmt::format("{}: error: contains must be a list of text", at(file, c)));
      if (auto k = entry["keys"]) {
        if (!k.IsMap()) errors.push_back(fmt::format("{}: error: keys must be a map of key path -> expectation", at(file, k)));
        else for (const auto& kv : k) read_bound(file, kv.second, fmt::format("'{}' of {}", kv.first.Scalar(), p), errors);
      }
    }
  }
  return errors;
}

nlohmann::json file_figure(const std::string& path, const std::string& figure, std::string& why) {
  if (figure == "points") {
    auto n = header_points(path, why);
    return n ? nlohmann::json(*n) : nlohmann::json();
  }
  if (figure == "leaves" || figure == "voxels") {
    auto n = octree_count(path, figure == "voxels", why);
    return n ? nlohmann::json(*n) : nlohmann::json();
  }
  const bool json_file = path.size() > 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  nlohmann::json doc;
  try {
    if (json_file) {
      std::ifstream in(path);
      doc = nlohmann::json::parse(in);
    } else {
      doc = to_json(YAML::LoadFile(path));
    }
  } catch (const std::exception& e) {
    why = std::string("cannot be parsed: ") + e.what();
    return {};
  }
  auto v = lookup(doc, figure, why);
  if (v.is_null() && why.empty()) why = fmt::format("holds nothing at '{}'", figure);
  return v;
}

}  // namespace cellmap::engine::fixture
