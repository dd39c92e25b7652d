#include "cell_files.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

#include "cellmap/yaml_reader.hpp"
#include "yaml_patch.hpp"

namespace cellmap::serve {

using json = nlohmann::ordered_json;

namespace {

json scalar_to_json(const YAML::Node& n) {
  const std::string& s = n.Scalar();
  if (n.Tag() == "!") return s;  // quoted in the file: a string whatever it looks like
  if (s == "true" || s == "false") return s == "true";
  if (s == "null" || s == "~") return nullptr;
  try {
    std::size_t used = 0;
    const double d = std::stod(s, &used);
    if (used == s.size()) return d;
  } catch (const std::exception&) {
  }
  return s;
}

}  // namespace

json yaml_to_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& e : n) a.push_back(yaml_to_json(e));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : n) o[kv.first.Scalar()] = yaml_to_json(kv.second);
      return o;
    }
    case YAML::NodeType::Scalar: return scalar_to_json(n);
    default: return nullptr;
  }
}

namespace {

// A plain scalar where YAML reads it back as this string (names, kinds, frames), double-quoted otherwise.
std::string text(const std::string& s) {
  static const std::regex plain(R"([A-Za-z_][A-Za-z0-9_.\-]*)");
  static const std::regex special("true|false|yes|no|on|off|y|n|null", std::regex::icase);
  if (std::regex_match(s, plain) && !std::regex_match(s, special)) return s;
  YAML::Emitter e;
  e << YAML::DoubleQuoted << s;
  return e.c_str();
}

// A value in YAML flow style. Numbers keep nlohmann's shortest round-trip text, so a value read back is the
// double the page sent.
std::string flow(const json& v, int depth = 0) {
  if (depth > 6) throw std::invalid_argument("value nested too deeply");
  if (v.is_number()) {
    if (v.is_number_float() && !std::isfinite(v.get<double>())) throw std::invalid_argument("a number is not finite");
    return v.dump();
  }
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_null()) return "null";
  if (v.is_string()) return text(v.get<std::string>());
  std::string s;
  if (v.is_array()) {
    s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + flow(v[i], depth + 1);
    return s + "]";
  }
  s = "{";
  bool first = true;
  for (const auto& [k, e] : v.items()) {
    s += (first ? "" : ", ") + text(k) + ": " + flow(e, depth + 1);
    first = false;
  }
  return s + "}";
}

void only_keys(const json& o, const std::set<std::string>& keys, const std::string& what) {
  if (!o.is_object()) throw std::invalid_argument(what + ": expected an object");
  for (const auto& [k, _] : o.items())
    if (!keys.count(k)) throw std::invalid_argument(what + ": unknown key '" + k + "'");
}

std::string flow_value(const json& v) { return flow(v); }

// A file of `frame:` plus one list, each item on its own line as the hand-written cell files are; the old file
// patched where it has one.
std::string frame_and_list(const json& doc, const std::string& list, const std::string& header,
                           const std::optional<std::string>& old) {
  only_keys(doc, {"frame", list}, list + " file");
  if (!doc.contains(list) || !doc[list].is_array()) throw std::invalid_argument(list + ": expected a list");
  for (std::size_t i = 0; i < doc[list].size(); ++i)
    if (!doc[list][i].is_object()) throw std::invalid_argument(list + " " + std::to_string(i + 1) + ": expected an object");
  for (const auto& [k, v] : doc.items()) flow(v);  // a value that cannot be written is refused before any patch
  if (old)
    if (auto patched = patch_yaml(*old, doc, list, flow_value)) return *patched;
  std::ostringstream os;
  os << header;
  if (doc.contains("frame")) os << "frame: " << flow(doc["frame"]) << "\n";
  if (doc[list].empty()) {
    os << list << ": []\n";
    return os.str();
  }
  os << list << ":\n";
  for (const auto& item : doc[list]) os << "  - " << flow(item) << "\n";
  return os.str();
}

}  // namespace

// Through YamlReader: the alias budget holds here too (yaml_to_json writes every alias's subtree out).
json yaml_file_to_json(const std::filesystem::path& file) {
  return yaml_to_json(cellmap::YamlReader{file.string()}.load());
}

std::string edits_yaml(const json& edits, const std::optional<std::string>& old) {
  return frame_and_list(edits, "edits", "# Voxel edits, written by cellmap serve (positions snap to the map's grid).\n", old);
}

std::string zones_yaml(const json& zones, const std::optional<std::string>& old) {
  return frame_and_list(zones, "zones", "# Safety zones, written by cellmap serve.\n", old);
}

std::string seed_yaml(const json& seed, const std::optional<std::string>& old) {
  only_keys(seed, {"position", "orientation"}, "seed");
  if (!seed.contains("position") || !seed.contains("orientation")) throw std::invalid_argument("seed: needs position and orientation");
  for (const auto& [k, v] : seed.items()) flow(v);
  if (old)
    if (auto patched = patch_yaml(*old, seed, "", flow_value)) return *patched;
  return "# The seed hologram's pose in the map (qx qy qz qw), written by cellmap serve.\nposition: " +
         flow(seed["position"]) + "\norientation: " + flow(seed["orientation"]) + "\n";
}

std::optional<std::string> read_text(const std::filesystem::path& file) {
  std::ifstream f(file, std::ios::binary);
  if (!f) return std::nullopt;
  std::ostringstream os;
  os << f.rdbuf();
  return os.str();
}

}  // namespace cellmap::serve
