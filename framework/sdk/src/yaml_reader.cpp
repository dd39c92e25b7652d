#include "cellmap/yaml_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cellmap/yaml_budget.hpp"

namespace cellmap {

std::string YamlReader::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return file;
  return file + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

void YamlReader::fail(const YAML::Node& n, const std::string& msg) const { throw Error(where(n) + ": " + msg); }

YAML::Node YamlReader::load() const {
  if (!std::filesystem::is_regular_file(file)) throw Error(file + ": no such file");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw Error(file + ": cannot read");
  check_budget(text.str());
  try {
    return YAML::Load(text.str());
  } catch (const YAML::Exception& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

YAML::Node YamlReader::parse(const std::string& text) const {
  check_budget(text);
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                ": YAML syntax error: " + e.msg);
  }
}

void YamlReader::check_budget(const std::string& text) const {
  if (const auto x = yaml_excess(text)) throw Error(fmt::format("{}:{}:{}: {}", file, x->line, x->column, x->message));
}

double YamlReader::real(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field + " must be a number");
  double v;
  if (!YAML::convert<double>::decode(n, v) || !std::isfinite(v))
    fail(n, field + " must be a finite number, got '" + n.Scalar() + "'");
  return v;
}

Eigen::Vector3d YamlReader::vec3(const YAML::Node& n, const std::string& field) const {
  if (!n.IsSequence() || n.size() != 3) fail(n, field + " must be a list of 3 numbers");
  return {real(n[0], field + "[0]"), real(n[1], field + "[1]"), real(n[2], field + "[2]")};
}

std::string YamlReader::str(const YAML::Node& n, const std::string& field) const {
  if (!n.IsScalar()) fail(n, field + " must be a string");
  return n.Scalar();
}

void YamlReader::only_keys(const YAML::Node& n, const std::set<std::string>& allowed, const std::string& what) const {
  if (!n.IsMap()) fail(n, what + " must be a mapping");
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(it->first, what + ": unknown key '" + k + "' (expected one of: " + list + ")");
    }
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key, const std::string& what) const {
  YAML::Node v = map[key];
  if (!v) fail(map, what + ": missing '" + key + "'");
  return v;
}

double YamlReader::real_in(const YAML::Node& n, const std::string& field, double lo, double hi) const {
  const double v = real(n, field);
  if (v < lo || v > hi) fail(n, fmt::format("{}: {} is outside [{}, {}]", field, n.Scalar(), lo, hi));
  return v;
}

double YamlReader::real_at(const YAML::Node& map, const std::string& key, const std::string& what, double lo,
                           double hi, std::optional<double> def) const {
  const YAML::Node n = map[key];
  if (!n && def) return *def;
  return real_in(required(map, key, what), what + "." + key, lo, hi);
}

Eigen::VectorXd YamlReader::reals_at(const YAML::Node& map, const std::string& key, const std::string& what,
                                     int len, double lo, double hi, std::optional<Eigen::VectorXd> def) const {
  const YAML::Node n = map[key];
  if (!n && def) return *def;
  required(map, key, what);
  const std::string field = what + "." + key;
  if (!n.IsSequence()) fail(n, fmt::format("{}: expected a list of {} numbers", field, len));
  if (static_cast<int>(n.size()) != len) fail(n, fmt::format("{}: expected {} numbers, got {}", field, len, n.size()));
  Eigen::VectorXd v(len);
  for (int i = 0; i < len; ++i) v[i] = real_in(n[i], fmt::format("{}[{}]", field, i), lo, hi);
  return v;
}

std::string YamlReader::str_at(const YAML::Node& map, const std::string& key, const std::string& what,
                               std::optional<std::string> def) const {
  const YAML::Node n = map[key];
  if (!n && def) return *def;
  return str(required(map, key, what), what + "." + key);
}

std::string yaml_quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string yaml_vector(const Eigen::Vector3d& v) { return fmt::format("[{}, {}, {}]", v[0], v[1], v[2]); }

}  // namespace cellmap
