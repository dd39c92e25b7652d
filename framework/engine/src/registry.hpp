#pragma once
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/plugin.hpp"

namespace cellmap::engine {

struct PluginInfo {
  std::string name;
  std::string version;
  std::string summary;
  std::string library;
  std::string fingerprint;
};

struct PluginFailure {
  std::string library;
  std::string reason;
};

struct RegisteredNode {
  NodeSpec spec;
  NodeFactory factory;
  const PluginInfo* plugin = nullptr;
};

struct RegisteredType {
  TypeSpec spec;
  const PluginInfo* plugin = nullptr;  // nullptr: built into the SDK
};

// Holds every node type and data type the loaded plugins declared. A spec is checked as it is added (known port
// types, sane parameter specs), so a broken plugin is refused with its name rather than failing mid-run.
class EngineRegistry final : public Registry {
 public:
  EngineRegistry();
  using Registry::add_type;
  void add_node(NodeSpec spec, NodeFactory factory) override;
  void add_type(TypeSpec spec) override;

  const RegisteredNode* find(const std::string& type) const;
  std::vector<std::string> node_types() const;
  const std::map<std::string, RegisteredNode>& nodes() const { return nodes_; }
  const std::map<std::string, RegisteredType>& types() const { return types_; }
  const std::vector<std::unique_ptr<PluginInfo>>& plugins() const { return plugins_; }
  const std::vector<PluginFailure>& failures() const { return failures_; }

  // Loading protocol used by the plugin loader.
  const PluginInfo* begin_plugin(PluginInfo info);
  void end_plugin();
  void fail(std::string library, std::string reason) { failures_.push_back({std::move(library), std::move(reason)}); }
  std::vector<std::string> take_spec_errors() { return std::move(spec_errors_); }

 private:
  void check_spec(const NodeSpec& spec);
  static void check_roles(const NodeSpec& spec, const std::function<void(const std::string&)>& bad);
  std::map<std::string, RegisteredNode> nodes_;
  std::map<std::string, RegisteredType> types_;
  std::vector<std::unique_ptr<PluginInfo>> plugins_;
  std::vector<PluginFailure> failures_;
  std::vector<std::string> spec_errors_;
  const PluginInfo* current_ = nullptr;
};

}  // namespace cellmap::engine
