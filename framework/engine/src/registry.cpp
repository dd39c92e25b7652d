#include "registry.hpp"

#include <fmt/format.h>

#include <regex>
#include <set>

#include "cellmap/types.hpp"

namespace cellmap::engine {

EngineRegistry::EngineRegistry() {
  add_type<PointCloud>("points in metres, optional normals and colours");
  add_type<TriangleMesh>("indexed triangle mesh, optional groups (OBJ objects)");
  add_type<DepthSequence>("depth frames with a per-pixel ray table and per-frame camera poses, loaded lazily");
  add_type<ScanSet>("point clouds with the sensor origin each was seen from");
  add_type<RigidTransform>("rigid transform between two named frames");
  add_type<RobotModel>("robot posed at a joint configuration: links, poses and shapes in its base frame");
  add_type<OccupancyMap>("OctoMap occupancy tree");
  add_type<ZoneSet>("named safety zones");
  add_type<VoxelEditSet>("user edits of an occupancy map");
  add_type<MetricReport>("named figures");
}

const PluginInfo* EngineRegistry::begin_plugin(PluginInfo info) {
  plugins_.push_back(std::make_unique<PluginInfo>(std::move(info)));
  current_ = plugins_.back().get();
  return current_;
}

void EngineRegistry::end_plugin() { current_ = nullptr; }

void EngineRegistry::add_type(TypeSpec spec) {
  if (types_.count(spec.name)) {
    spec_errors_.push_back(fmt::format("data type '{}' is already registered", spec.name));
    return;
  }
  const std::string name = spec.name;
  types_[name] = RegisteredType{std::move(spec), current_};
}

void EngineRegistry::check_spec(const NodeSpec& spec) {
  static const std::regex kType(R"(^[a-z][a-z0-9_]*\.[a-z][a-z0-9_]*$)");
  auto bad = [&](const std::string& why) { spec_errors_.push_back(fmt::format("node type '{}': {}", spec.type, why)); };
  if (!std::regex_match(spec.type, kType)) bad("name must be 'group.name' in lower case");
  std::set<std::string> seen;
  for (const auto* ports : {&spec.inputs, &spec.outputs}) {
    seen.clear();
    for (const auto& p : *ports) {
      if (!seen.insert(p.name).second) bad(fmt::format("port '{}' declared twice", p.name));
      else if (!types_.count(p.type)) bad(fmt::format("port '{}' has unknown data type '{}'", p.name, p.type));
    }
  }
  seen.clear();
  for (const auto& p : spec.params) {
    if (!seen.insert(p.name).second) bad(fmt::format("parameter '{}' declared twice", p.name));
    if (p.type == ParamType::Choice && p.choices.empty()) bad(fmt::format("parameter '{}' has no choices", p.name));
    if (p.min && p.max && *p.min > *p.max) bad(fmt::format("parameter '{}' has min > max", p.name));
  }
  check_roles(spec, bad);
}

// Each role on what it is for (cellmap/roles.hpp): a file role on an input_path parameter, a port role on a port
// of its data type, a figure with a label; a single role at most once in a node.
void EngineRegistry::check_roles(const NodeSpec& spec, const std::function<void(const std::string&)>& bad) {
  std::set<Role> single;
  auto claim = [&](Role r, RoleTarget target, const std::string& what, const std::string& type) {
    const RoleInfo& info = role_info(r);
    if (info.target != target) bad(fmt::format("role {} cannot be on {}", info.name, what));
    else if (!info.data_type.empty() && type != info.data_type)
      bad(fmt::format("role {} needs a {} port, not {} ({})", info.name, info.data_type, what, type));
    else if (info.single && !single.insert(r).second) bad(fmt::format("role {} declared twice", info.name));
  };
  for (const auto& p : spec.params) {
    if (!p.role) continue;
    if (p.type != ParamType::InputPath)
      bad(fmt::format("role {} needs an input_path parameter, not '{}' ({})", role_info(*p.role).name, p.name,
                      to_string(p.type)));
    else claim(*p.role, RoleTarget::Parameter, fmt::format("parameter '{}'", p.name), "");
  }
  for (const auto& p : spec.inputs)
    if (p.role) claim(*p.role, RoleTarget::Input, fmt::format("input '{}'", p.name), p.type);
  for (const auto& p : spec.outputs)
    if (p.role) claim(*p.role, RoleTarget::Output, fmt::format("output '{}'", p.name), p.type);
  std::set<std::pair<Role, std::string>> metrics;
  for (const auto& m : spec.metric_roles) {
    const RoleInfo& info = role_info(m.role);
    if (info.target != RoleTarget::Metric) bad(fmt::format("role {} cannot be on metric '{}'", info.name, m.metric));
    else if (m.metric.empty()) bad(fmt::format("role {} names no metric", info.name));
    else if (!metrics.insert({m.role, m.metric}).second) bad(fmt::format("metric '{}' has role {} twice", m.metric, info.name));
    else if ((m.role == Role::Figure || m.role == Role::Doubt) && m.label.empty())
      bad(fmt::format("figure '{}' has no label", m.metric));
    else if (m.decimals < 0 || m.decimals > 9) bad(fmt::format("figure '{}' has {} decimals (0 to 9)", m.metric, m.decimals));
    else if (m.role == Role::Doubt && !(m.limit > 0)) bad(fmt::format("doubt '{}' needs a limit above 0", m.metric));
  }
}

void EngineRegistry::add_node(NodeSpec spec, NodeFactory factory) {
  const std::size_t before = spec_errors_.size();
  check_spec(spec);
  if (spec_errors_.size() != before) return;
  if (auto it = nodes_.find(spec.type); it != nodes_.end()) {
    spec_errors_.push_back(fmt::format("node type '{}' is already provided by {}; kept that one", spec.type,
                                       it->second.plugin ? it->second.plugin->library : "the engine"));
    return;
  }
  const std::string type = spec.type;
  nodes_.emplace(type, RegisteredNode{std::move(spec), std::move(factory), current_});
}

const RegisteredNode* EngineRegistry::find(const std::string& type) const {
  auto it = nodes_.find(type);
  return it == nodes_.end() ? nullptr : &it->second;
}

std::vector<std::string> EngineRegistry::node_types() const {
  std::vector<std::string> out;
  for (const auto& [k, _] : nodes_) out.push_back(k);
  return out;
}

}  // namespace cellmap::engine
