#pragma once
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/node.hpp"
#include "diagnostics.hpp"
#include "graph.hpp"
#include "registry.hpp"

namespace cellmap::engine {

struct Source {
  std::size_t node;  // index into Plan::nodes
  std::string port;
};

struct FileParam {
  std::string param;
  std::filesystem::path path;
};

struct PlannedNode {
  const GraphNode* graph = nullptr;
  const RegisteredNode* reg = nullptr;
  std::vector<ParamSpec> specs;  // Params points here: keep it alive with the node
  Params params;
  std::unique_ptr<Node> instance;
  std::vector<std::pair<std::string, std::vector<Source>>> inputs;
  std::vector<FileParam> input_files;
  std::vector<FileParam> output_files;
};

// A validated graph: every node created, every wire typed, in a topological order.
struct Plan {
  Graph graph;
  std::vector<PlannedNode> nodes;
  std::vector<std::size_t> order;
};

struct PlanOptions {
  std::filesystem::path out_dir;  // where output_path parameters resolve
  bool create_nodes = true;
};

// Checks the graph against the registry; every problem goes to diag. The plan is usable only if diag is empty.
std::unique_ptr<Plan> make_plan(Graph graph, const EngineRegistry& registry, const PlanOptions& opt,
                                Diagnostics& diag);

}  // namespace cellmap::engine
