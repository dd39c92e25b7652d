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
