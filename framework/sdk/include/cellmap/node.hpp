#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cellmap/params.hpp"
#include "cellmap/roles.hpp"

namespace cellmap {

class Context;

struct PortSpec {
  std::string name;
  std::string type;  // a registered type name, e.g. "cloud"
  std::string doc;
  bool required = true;  // inputs only: must be wired
  bool multiple = false;  // inputs only: takes a list of wires
  std::optional<Role> role;  // what the port is to the editor (cellmap/roles.hpp)
};

// What a node type declares about itself, next to its code (BehaviorTree.CPP's providedPorts, PDAL's options):
// the engine checks a whole graph against these before any data flows.
struct NodeSpec {
  std::string type;     // "filter.voxel_grid"
  std::string summary;  // one line
  std::string doc;      // paragraphs, for `cellmap describe`
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  std::vector<MetricRole> metric_roles;  // the metrics the editor reads (cellmap/roles.hpp)

  NodeSpec(std::string type_, std::string summary_) : type(std::move(type_)), summary(std::move(summary_)) {}

  // `role`, when given, says what the port is to the editor (cellmap/roles.hpp).
  template <class T>
  NodeSpec& input(std::string name, std::string doc_, std::optional<Role> role = {}) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, false, role});
    return *this;
  }
  template <class T>
  NodeSpec& optional_input(std::string name, std::string doc_, std::optional<Role> role = {}) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), false, false, role});
    return *this;
  }
  // One or more wires into the same port, in the order the graph lists them.
  template <class T>
  NodeSpec& multi_input(std::string name, std::string doc_, std::optional<Role> role = {}) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, true, role});
    return *this;
  }
  template <class T>
  NodeSpec& output(std::string name, std::string doc_, std::optional<Role> role = {}) {
    outputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, false, role});
    return *this;
  }
  // A metric a person reads: shown as `label`, the value times `scale` in `unit` with `decimals` decimals.
  NodeSpec& figure(std::string metric, std::string label, std::string unit = {}, double scale = 1, int decimals = 3) {
    metric_roles.push_back({Role::Figure, std::move(metric), std::move(label), std::move(unit), scale, decimals, 0});
    return *this;
  }
  // A figure that is a standard deviation of the result: above `limit` (in `unit`) the result is uncertain.
  NodeSpec& doubt(std::string metric, std::string label, std::string unit, double scale, int decimals, double limit) {
    metric_roles.push_back({Role::Doubt, std::move(metric), std::move(label), std::move(unit), scale, decimals, limit});
    return *this;
  }
  // Any other metric role (Role::FreeSpace).
  NodeSpec& metric_role(Role role, std::string metric) {
    metric_roles.push_back({role, std::move(metric), {}, {}, 1, 3, 0});
    return *this;
  }
  NodeSpec& param(ParamSpec p) { params.push_back(std::move(p)); return *this; }
  NodeSpec& describe(std::string d) { doc = std::move(d); return *this; }
};

// A node instance. Its params(ParamBinder&) declares and fills every parameter (cellmap/bind.hpp), refusing a bad
// combination with a ParamError; run() reads inputs, publishes every output and may be called from any thread.
class Node {
 public:
  virtual ~Node() = default;
  virtual void run(Context& ctx) = 0;
};

using NodeFactory = std::function<std::unique_ptr<Node>(const Params&)>;

}  // namespace cellmap
