#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <ostream>

#include "cellmap/engine/engine.hpp"
#include "suggest.hpp"
#include "registry.hpp"

namespace cellmap::engine {

namespace {

std::string value_text(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t> || std::is_same_v<T, double>) return fmt::format("{}", x);
        else if constexpr (std::is_same_v<T, std::string>) return x.empty() ? "\"\"" : x;
        else if constexpr (std::is_same_v<T, std::vector<double>>) return fmt::format("[{}]", fmt::join(x, ", "));
        else if constexpr (std::is_same_v<T, std::vector<std::string>>) return fmt::format("[{}]", fmt::join(x, ", "));
        else return x.empty() ? "{}" : "{...}";
      },
      v);
}

std::string range_text(const ParamSpec& p) {
  if (p.type == ParamType::Choice) return fmt::format("{}", fmt::join(p.choices, "|"));
  std::string lo = p.min ? fmt::format("{}", *p.min) : "", hi = p.max ? fmt::format("{}", *p.max) : "";
  if (lo.empty() && hi.empty()) return "";
  return fmt::format("[{}, {}]", lo.empty() ? "-inf" : lo, hi.empty() ? "inf" : hi);
}

nlohmann::json param_schema(const ParamSpec& p) {
  using nlohmann::json;
  json s;
  switch (p.type) {
    case ParamType::Bool: s["type"] = "boolean"; break;
    case ParamType::Int: s["type"] = "integer"; break;
    case ParamType::Real: s["type"] = "number"; break;
    case ParamType::String:
    case ParamType::InputPath:
    case ParamType::OutputPath: s["type"] = "string"; break;
    case ParamType::Choice: s["enum"] = p.choices; break;
    case ParamType::Vector:
      s["type"] = "array";
      s["items"] = {{"type", "number"}};
      if (p.length >= 0) s["minItems"] = s["maxItems"] = p.length;
      break;
    case ParamType::StringList: s["type"] = "array"; s["items"] = {{"type", "string"}}; break;
    case ParamType::RealMap: s["type"] = "object"; s["additionalProperties"] = {{"type", "number"}}; break;
    case ParamType::StringMap: s["type"] = "object"; s["additionalProperties"] = {{"type", "string"}}; break;
  }
  if (p.min) (p.type == ParamType::Vector ? s["items"]["minimum"] : s["minimum"]) = *p.min;
  if (p.max) (p.type == ParamType::Vector ? s["items"]["maximum"] : s["maximum"]) = *p.max;
  std::string d = p.doc;
  if (!p.unit.empty()) d += " [" + p.unit + "]";
  s["description"] = d;
  if (p.default_value) s["default"] = std::visit([](const auto& x) { return json(x); }, *p.default_value);
  // ${name} substitution makes any parameter legal as a string too.
  return json{{"anyOf", json::array({s, {{"type", "string"}, {"pattern", "\\$\\{[A-Za-z_][A-Za-z0-9_]*\\}"}}})}};
}

}  // namespace

// The parameter table a plugin README shows: generated, so the README cannot drift from the spec
// (ctest docs.parameter_tables compares them).
static void markdown_table(const NodeSpec& s, std::ostream& out) {
  out << "| parameter | type | default | range | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& p : s.params) {
    std::string type(to_string(p.type));
    if (p.length >= 0) type += fmt::format(" of {}", p.length);
    const std::string def = p.required ? "required" : p.default_value ? value_text(*p.default_value) : "optional";
    std::string doc = p.doc;
    for (std::size_t i = 0; (i = doc.find('|', i)) != std::string::npos; i += 2) doc.replace(i, 1, "\\|");
    std::string range = range_text(p);
    for (std::size_t i = 0; (i = range.find('|', i)) != std::string::npos; i += 2) range.replace(i, 1, "\\|");
    out << fmt::format("| {} | {} | {} | {} | {} | {} |\n", p.name, type, def, range, p.unit, doc);
  }
}

// What the node's parameters, ports and metrics are to the editor (cellmap/roles.hpp), when it declares any.
static void print_roles(const NodeSpec& s, std::ostream& out) {
  std::vector<std::pair<std::string, std::string>> rows;  // role, what has it
  for (const auto& p : s.params)
    if (p.role) rows.emplace_back(role_info(*p.role).name, "parameter " + p.name);
  for (const auto& p : s.inputs)
    if (p.role) rows.emplace_back(role_info(*p.role).name, "input " + p.name);
  for (const auto& p : s.outputs)
    if (p.role) rows.emplace_back(role_info(*p.role).name, "output " + p.name);
  for (const auto& m : s.metric_roles) {
    std::string what = "metric " + m.metric;
    if (!m.label.empty())
      what += fmt::format(": shown as \"{}\"{}{}", m.label,
                          m.unit.empty() ? "" : fmt::format(" in {}", m.unit),
                          m.scale == 1 ? "" : fmt::format(" (x {})", m.scale));
    if (m.role == Role::Doubt) what += fmt::format(", uncertain above {} {}", m.limit, m.unit);
    rows.emplace_back(role_info(m.role).name, what);
  }
  if (rows.empty()) return;
  out << "editor roles (docs/plugins.md):\n";
  for (const auto& [role, what] : rows) out << fmt::format("  {:<16} {}\n", role, what);
}

int Engine::describe(const std::string& type, std::ostream& out, std::ostream& err, bool markdown) const {
  const auto* rn = registry_->find(type);
  if (!rn) {
    err << fmt::format("error: unknown node type '{}'{}\n", type, did_you_mean(type, registry_->node_types()));
    return kExitInvalid;
  }
  const auto& s = rn->spec;
  if (markdown) {
    markdown_table(s, out);
    return kExitOk;
  }
  out << fmt::format("{} — {}\n", s.type, s.summary);
  if (rn->plugin) out << fmt::format("plugin: {} {} ({})\n", rn->plugin->name, rn->plugin->version, rn->plugin->library);
  if (!s.doc.empty()) out << "\n" << s.doc << "\n";
  out << "\ninputs:\n";
  if (s.inputs.empty()) out << "  (none)\n";
  for (const auto& p : s.inputs)
    out << fmt::format("  {:<16} {:<15} {}{}\n", p.name, p.type,
                       p.multiple ? "(one or more) " : (p.required ? "" : "(optional) "), p.doc);
  out << "outputs:\n";
  if (s.outputs.empty()) out << "  (none)\n";
  for (const auto& p : s.outputs) out << fmt::format("  {:<16} {:<15} {}\n", p.name, p.type, p.doc);
  out << "parameters:\n";
  if (s.params.empty()) out << "  (none)\n";
  for (const auto& p : s.params) {
    const std::string def = p.required ? "required" : p.default_value ? "default " + value_text(*p.default_value) : "optional";
    const std::string range = range_text(p).empty() ? ""
                              : (p.type == ParamType::Choice ? ", one of " : ", range ") + range_text(p);
    out << fmt::format("  {:<16} {:<12} {}{}{}\n", p.name, to_string(p.type), def, range,
                       p.unit.empty() ? "" : ", unit " + p.unit);
    if (p.length >= 0) out << fmt::format("  {:<16} {} numbers\n", "", p.length);
    if (!p.doc.empty()) out << fmt::format("  {:<16} {}\n", "", p.doc);
  }
  print_roles(s, out);
  return kExitOk;
}

int Engine::schema(std::ostream& out) const {
  using nlohmann::json;
  json variants = json::array();
  for (const auto& [type, rn] : registry_->nodes()) {
    json params = json::object();
    json required = json::array();
    for (const auto& p : rn.spec.params) {
      params[p.name] = param_schema(p);
      if (p.required) required.push_back(p.name);
    }
    json inputs = json::object();
    for (const auto& p : rn.spec.inputs) {
      json wire = {{"type", "string"}, {"pattern", "^[A-Za-z_][A-Za-z0-9_/\\-]*\\.[A-Za-z_][A-Za-z0-9_]*$"},
                   {"description", p.type + ": " + p.doc}};
      inputs[p.name] = p.multiple ? json{{"type", "array"}, {"items", wire}} : wire;
    }
    json node = {{"type", "object"},
                 {"description", rn.spec.summary},
                 {"properties",
                  {{"id", {{"type", "string"}}},
                   {"type", {{"const", type}}},
                   {"doc", {{"type", "string"}}},
                   {"params", {{"type", "object"}, {"properties", params}, {"additionalProperties", false}, {"required", required}}},
                   {"inputs", {{"type", "object"}, {"properties", inputs}, {"additionalProperties", false}}}}},
                 {"required", {"id", "type"}},
                 {"additionalProperties", false}};
    variants.push_back(node);
  }
  variants.push_back({{"type", "object"},
                      {"description", "a sub-graph included from another file"},
                      {"properties",
                       {{"id", {{"type", "string"}}},
                        {"include", {{"type", "string"}}},
                        {"doc", {{"type", "string"}}},
                        {"params", {{"type", "object"}}},
                        {"inputs", {{"type", "object"}}}}},
                      {"required", {"id", "include"}},
                      {"additionalProperties", false}});
  json schema = {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                 {"title", "cellmap graph"},
                 {"type", "object"},
                 {"properties",
                  {{"cellmap", {{"const", 1}}},
                   {"description", {{"type", "string"}}},
                   {"params", {{"type", "object"}}},
                   {"inputs", {{"type", "object"}}},
                   {"outputs", {{"type", "object"}, {"additionalProperties", {{"type", "string"}}}}},
                   {"nodes", {{"type", "array"}, {"items", {{"oneOf", variants}}}}}}},
                 {"required", {"nodes"}},
                 {"additionalProperties", false}};
  out << schema.dump(2) << "\n";
  return kExitOk;
}

}  // namespace cellmap::engine
