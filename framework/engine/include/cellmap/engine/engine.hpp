#pragma once
#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "cellmap/data.hpp"
#include "cellmap/node.hpp"
#include "cellmap/types/metrics.hpp"

namespace cellmap::engine {

class EngineRegistry;
class NodeCache;

struct RunRequest {
  std::filesystem::path graph;
  std::vector<std::pair<std::string, std::string>> sets;  // --set name=value
  std::filesystem::path out_dir;                          // empty: ./cellmap-out/<graph stem>
  int jobs = 0;                                           // 0: every core
  bool validate_only = false;
  bool profile = false;  // print where the time went (print_profile) after the run
};

// One node of a run as a caller of Engine::run sees it (cellmap serve shows these values).
struct NodeView {
  std::string id;
  std::string type;
  const std::map<std::string, DataPtr>& outputs;
  const std::vector<std::pair<std::string, MetricValue>>& metrics;
  bool cached;
  std::vector<std::pair<std::string, std::vector<std::string>>> inputs;  // port, its sources as "node.port"
};

// Where a run writes: --out, or ./cellmap-out/<graph name>; absolute.
std::filesystem::path output_folder(const RunRequest& req);

// A node that publishes values it already holds instead of running: a live run's source and per-frame nodes
// (cellmap/engine/live.hpp) on a scheduled pass. `salt` goes into its cache key (the frames it has integrated),
// so a node it feeds is a cache hit only when nothing new came.
struct GivenNode {
  std::map<std::string, DataPtr> outputs;
  std::vector<std::pair<std::string, MetricValue>> metrics;
  std::string salt;
};

struct RunHooks {
  NodeCache* cache = nullptr;               // remembered values: only what changed runs again
  std::function<void(const NodeView&)> on_node;  // after each node, on its thread, in any order
  const std::map<std::string, GivenNode>* given = nullptr;  // by node id; such a node does not run
  // The run is no longer wanted once this turns true (a live pass that the walk's last pass supersedes): no node
  // starts after it, a running node sees Context::cancelled, and the run writes nothing (its staged outputs are
  // discarded) and returns kExitInterrupted with the error "abandoned".
  const std::atomic<bool>* abandon = nullptr;
};

// A node of the graph that declares an editor role (cellmap/roles.hpp): how the editor and the other runner
// commands find a cell's files and pieces, never by a plugin's node type, port or parameter name.
struct RoleBinding {
  Role role;
  std::string node;            // fully qualified node id
  std::string name;            // the parameter, port or metric that has the role
  std::filesystem::path file;  // a file role: the file, resolved
  MetricRole metric;           // a metric role: its label, unit and limit
};

// Exit statuses the runner returns.
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;    // a node failed while running
constexpr int kExitInvalid = 2;   // the graph did not validate, nothing was run or written
constexpr int kExitInterrupted = 130;

// The folders searched for plugins, in order: each of `explicit_dirs` (--plugin-path), each entry of
// CELLMAP_PLUGIN_PATH, then the folder installed next to the runner (<exe>/../lib/cellmap/plugins).
std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& explicit_dirs);

// A node's parameters from YAML text ("name: value" lines), converted and range-checked exactly as a graph's
// are (relative input paths against base_dir, output paths under out_dir): unknown names, wrong types, values out
// of range and missing required ones throw Error with the validator's line. cellmap/testing.hpp uses it.
std::map<std::string, ParamValue> convert_params(const NodeSpec& spec, const std::string& yaml,
                                                 const std::filesystem::path& base_dir,
                                                 const std::filesystem::path& out_dir);

// Asks the running nodes to stop (Context::cancelled turns true). Async-signal-safe, for a SIGINT handler;
// returns whether a cancel had already been asked for.
bool request_cancel() noexcept;
// Whether a cancel has been asked for (by request_cancel): for a long-lived command that outlives one run.
bool cancel_requested() noexcept;

// The runner's whole behaviour behind its command line: one Engine per process.
class Engine {
 public:
  explicit Engine(const std::vector<std::filesystem::path>& plugin_dirs);
  ~Engine();

  int run(const RunRequest& req, std::ostream& out, std::ostream& err, const RunHooks& hooks = {});
  // The roles the graph's nodes declare, by node id, after --set and path resolution (a file parameter the graph
  // leaves unset and an input it leaves unwired have none); throws Error with the diagnostics if it is invalid.
  std::vector<RoleBinding> roles(const RunRequest& req);
  int list_plugins(std::ostream& out, std::ostream& err) const;
  // markdown: only the parameter table, as a plugin README shows it.
  int describe(const std::string& type, std::ostream& out, std::ostream& err, bool markdown = false) const;
  int schema(std::ostream& out) const;
  int dot(const RunRequest& req, std::ostream& out, std::ostream& err);
  // Rolls back what runs killed while writing into `dir` left (a half-done commit, temp files); `run` does
  // this first for its own output folder. Exit 0, or 1 with one line per file that could not be put back.
  static int recover(const std::filesystem::path& dir, std::ostream& out, std::ostream& err);
  // Runs every *.fixture.yaml below dir (or the one fixture file dir names) through `runner` (this executable)
  // and prints PASS/FAIL lines; with `measure`, also each bounded figure's value now beside the one measured.
  // Static: each fixture runs in a child runner, so the caller needs no loaded plugins.
  static int check(const std::filesystem::path& dir, const std::filesystem::path& runner,
                   const std::vector<std::filesystem::path>& plugin_dirs, int jobs, bool measure, std::ostream& out);

  // Plugins that were refused, one line each, for the runner to warn about.
  std::vector<std::string> load_warnings() const;

 private:
  friend class LiveRun;
  std::unique_ptr<EngineRegistry> registry_;
};

}  // namespace cellmap::engine
