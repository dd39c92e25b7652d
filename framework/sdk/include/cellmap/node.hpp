#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/params.hpp"

namespace cellmap {

class Context;

struct PortSpec {
  std::string name;
  std::string type;  // a registered type name, e.g. "cloud"
  std::string doc;
  bool required = true;  // inputs only: must be wired
  bool multiple = false;  // inputs only: takes a list of wires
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

  NodeSpec(std::string type_, std::string summary_) : type(std::move(type_)), summary(std::move(summary_)) {}

  template <class T>
  NodeSpec& input(std::string name, std::string doc_) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, false});
    return *this;
  }
  template <class T>
  NodeSpec& optional_input(std::string name, std::string doc_) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), false, false});
    return *this;
  }
  // One or more wires into the same port, in the order the graph lists them.
  template <class T>
  NodeSpec& multi_input(std::string name, std::string doc_) {
    inputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, true});
    return *this;
  }
  template <class T>
  NodeSpec& output(std::string name, std::string doc_) {
    outputs.push_back({std::move(name), std::string(T::kType), std::move(doc_), true, false});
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
