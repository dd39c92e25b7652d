#pragma once
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/error.hpp"
#include "diagnostics.hpp"

namespace cellmap::engine {

// "node.port" after sub-graphs are flattened: node is the fully qualified id ("clean/outlier").
struct Wire {
  std::string node;
  std::string port;
  Location where;
};

// A parameter value after ${...} substitution. base_dir is the folder of the file whose text produced the
// value, so a relative path resolves against the graph that wrote it, not the one that used it.
struct RawParam {
  YAML::Node value;
  Location where;
  std::filesystem::path base_dir;
  bool chosen = true;  // false: a graph's default passed on unchanged, which the node need not read
};

struct InputBinding {
  std::string port;
  Location where;
  std::vector<Wire> wires;
  // Set when the wire was `graph.X` and the include gave no X, so that an unconnected required input is reported
  // where the includer forgot it, not inside the sub-graph.
  struct Unwired {
    Location include;   // the include's id
    std::string id, file, input;  // the include, its sub-graph file, and X
  };
  std::optional<Unwired> unwired_by;
};

struct GraphNode {
  std::string id;
  std::string type;
  Location where;       // the list item
  Location type_where;  // the type scalar
  std::map<std::string, RawParam> params;
  std::map<std::string, Location> param_key_where;
  std::vector<InputBinding> inputs;
  std::string canonical() const;  // id, type, parameter values as YAML, wires: one node's part of Graph::canonical
};

// A graph with every include flattened into one list of nodes.
struct Graph {
  std::filesystem::path file;
  std::vector<GraphNode> nodes;
  std::vector<std::filesystem::path> files;     // the graph and every file it includes
  std::map<std::string, std::string> params;    // root parameters after --set, as text for the report
  std::string canonical() const;                // stable text of the flattened graph, for the hash
  std::string hash() const;                     // "fnv1a64:<hex>" of canonical()
};

// A --set from the command line: "name=value", value parsed as YAML.
struct Override {
  std::string name;
  std::string text;
};

// Loads and flattens; every problem goes to diag with its file:line:col. Returns what could be loaded.
Graph load_graph(const std::filesystem::path& file, const std::vector<Override>& sets, Diagnostics& diag);

}  // namespace cellmap::engine
