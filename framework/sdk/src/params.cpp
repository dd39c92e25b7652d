#include "cellmap/params.hpp"
#include "cellmap/real_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace cellmap {

RealText parse_real_text(const std::string& text, double& out) {
  std::string t = text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  const std::size_t sign = !t.empty() && (t[0] == '-' || t[0] == '+');
  if (t.compare(sign, std::string::npos, ".nan") == 0 || t.compare(sign, std::string::npos, ".inf") == 0) {
    out = std::numeric_limits<double>::quiet_NaN();
    return RealText::NotFinite;
  }
  // strtod also reads hexadecimal ("0x10"), which YAML and every graph author would read as something else.
  if (t.empty() || t.find('x') != std::string::npos || std::isspace(static_cast<unsigned char>(t[0])))
    return RealText::NotANumber;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  if (!end || *end != '\0') return RealText::NotANumber;
  return std::isfinite(out) ? RealText::Number : RealText::NotFinite;
}

std::string_view to_string(ParamType t) {
  switch (t) {
    case ParamType::Bool: return "bool";
    case ParamType::Int: return "int";
    case ParamType::Real: return "real";
    case ParamType::String: return "string";
    case ParamType::Choice: return "choice";
    case ParamType::InputPath: return "input_path";
    case ParamType::OutputPath: return "output_path";
    case ParamType::Vector: return "vector";
    case ParamType::StringList: return "string_list";
    case ParamType::RealMap: return "real_map";
    case ParamType::StringMap: return "string_map";
  }
  return "?";
}

namespace {
ParamSpec make(std::string name, ParamType t, std::optional<ParamValue> def) {
  ParamSpec p;
  p.name = std::move(name);
  p.type = t;
  p.default_value = std::move(def);
  return p;
}
}  // namespace

ParamSpec ParamSpec::boolean(std::string name, bool def) { return make(std::move(name), ParamType::Bool, def); }
ParamSpec ParamSpec::integer(std::string name, std::int64_t def) {
  return make(std::move(name), ParamType::Int, def);
}
ParamSpec ParamSpec::real(std::string name, double def) { return make(std::move(name), ParamType::Real, def); }
ParamSpec ParamSpec::string(std::string name, std::string def) {
  return make(std::move(name), ParamType::String, std::move(def));
}
ParamSpec ParamSpec::choice(std::string name, std::string def, std::vector<std::string> choices) {
  auto p = make(std::move(name), ParamType::Choice, std::move(def));
  p.choices = std::move(choices);
  return p;
}
ParamSpec ParamSpec::input_path(std::string name) {
  auto p = make(std::move(name), ParamType::InputPath, std::nullopt);
  p.required = true;
  return p;
}
ParamSpec ParamSpec::output_path(std::string name, std::string def) {
  auto p = make(std::move(name), ParamType::OutputPath, std::nullopt);
  if (def.empty()) p.required = true;
  else p.default_value = std::move(def);
  return p;
}
ParamSpec ParamSpec::vector(std::string name, std::vector<double> def, int length) {
  auto p = make(std::move(name), ParamType::Vector, std::move(def));
  p.length = length;
  return p;
}
ParamSpec ParamSpec::string_list(std::string name, std::vector<std::string> def) {
  return make(std::move(name), ParamType::StringList, std::move(def));
}
ParamSpec ParamSpec::real_map(std::string name) {
  return make(std::move(name), ParamType::RealMap, std::map<std::string, double>{});
}
ParamSpec ParamSpec::string_map(std::string name) {
  return make(std::move(name), ParamType::StringMap, std::map<std::string, std::string>{});
}

Params::Params(const std::vector<ParamSpec>* specs, std::map<std::string, ParamValue> set_values,
               std::set<std::string> passed_on)
    : specs_(specs), values_(std::move(set_values)), passed_on_(std::move(passed_on)) {}

const ParamSpec& Params::spec(const std::string& name) const {
  if (specs_)
    for (const auto& s : *specs_)
      if (s.name == name) return s;
  throw ParamError(name, fmt::format("parameter '{}' is read by the node but not declared in its spec", name));
}

bool Params::has(const std::string& name) const {
  spec(name);
  mark_read(name);
  return values_.count(name) != 0;
}

bool Params::has_default(const std::string& name) const { return spec(name).default_value.has_value(); }

const ParamValue& Params::value(const std::string& name) const {
  const auto& s = spec(name);
  mark_read(name);
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  if (s.default_value) return *s.default_value;
  throw ParamError(name, fmt::format("parameter '{}' is required", name));
}

std::vector<std::string> Params::unread() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : values_)
    if (!read_.count(k)) out.push_back(k);
  return out;
}

namespace {
template <class T>
const T& as(const ParamValue& v, const std::string& name, const char* want) {
  if (const T* p = std::get_if<T>(&v)) return *p;
  throw ParamError(name, fmt::format("parameter '{}' is not a {}", name, want));
}

double as_real(const ParamValue& v, const std::string& name) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw ParamError(name, fmt::format("parameter '{}' is not a number", name));
}
}  // namespace

template <class T>
T Params::get(const std::string& name) const {
  const ParamValue& v = value(name);
  if constexpr (std::is_same_v<T, bool>) {
    return as<bool>(v, name, "boolean");
  } else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, float>) {
    return static_cast<T>(as_real(v, name));
  } else if constexpr (std::is_integral_v<T>) {
    const auto i = as<std::int64_t>(v, name, "integer");
    if (i < static_cast<std::int64_t>(std::numeric_limits<T>::min()) ||
        static_cast<std::uint64_t>(std::max<std::int64_t>(i, 0)) >
            static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
      throw ParamError(name, fmt::format("parameter '{}' = {} does not fit the node's integer", name, i));
    return static_cast<T>(i);
  } else if constexpr (std::is_same_v<T, std::filesystem::path>) {
    return std::filesystem::path(as<std::string>(v, name, "path"));
  } else {
    return as<T>(v, name, "value of the declared type");
  }
}

#define CELLMAP_PARAMS_GET_(T) template T Params::get<T>(const std::string&) const;
CELLMAP_PARAM_TYPES(CELLMAP_PARAMS_GET_)
#undef CELLMAP_PARAMS_GET_

}  // namespace cellmap
