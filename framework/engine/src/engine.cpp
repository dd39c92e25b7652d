#include "cellmap/engine/engine.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <ostream>
#include <thread>

#include "cellmap/engine/node_cache.hpp"
#include "executor.hpp"
#include "node_key.hpp"
#include "graph.hpp"
#include "plan.hpp"
#include "plugin_loader.hpp"
#include "registry.hpp"
#include "report.hpp"
#include "staging.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

Engine::Engine(const std::vector<fs::path>& plugin_dirs) : registry_(std::make_unique<EngineRegistry>()) {
  load_plugins(plugin_dirs, *registry_);
}

Engine::~Engine() = default;

fs::path output_folder(const RunRequest& req) {
  return fs::absolute(req.out_dir.empty() ? fs::current_path() / "cellmap-out" / req.graph.stem() : req.out_dir);
}

std::vector<std::string> Engine::load_warnings() const {
  std::vector<std::string> out;
  for (const auto& f : registry_->failures()) out.push_back(fmt::format("plugin {} not loaded: {}", f.library, f.reason));
  return out;
}

namespace {


std::vector<Override> overrides(const RunRequest& req) {
  std::vector<Override> o;
  for (const auto& [k, v] : req.sets) o.push_back({k, v});
  return o;
}

void print(const Diagnostics& d, std::ostream& err) {
  for (const auto& l : d.lines()) err << l << "\n";
}

}  // namespace

int Engine::run(const RunRequest& req, std::ostream& out, std::ostream& err, const RunHooks& hooks) {
  const fs::path out_dir = output_folder(req);
  Diagnostics diag;
  Graph g = load_graph(req.graph, overrides(req), diag);
  if (!diag.empty()) {
    print(diag, err);
    return kExitInvalid;
  }
  auto plan = make_plan(std::move(g), *registry_, PlanOptions{out_dir, true}, diag);
  if (!diag.empty()) {
    print(diag, err);
    return kExitInvalid;
  }
  if (req.validate_only) {
    out << fmt::format("{}: ok, {} nodes\n", req.graph.string(), plan->nodes.size());
    return kExitOk;
  }

  const int jobs = req.jobs > 0 ? req.jobs : std::max(1u, std::thread::hardware_concurrency());
  if (fs::is_directory(out_dir) && recover(out_dir, out, err) != kExitOk) return kExitFailed;
  Staging staging(out_dir);
  ExecOptions eo{jobs, static_cast<bool>(isatty(STDERR_FILENO)) && !std::getenv("CI")};
  std::map<std::size_t, const GivenNode*> given;
  std::map<std::size_t, std::string> salt;
  if (hooks.given)
    for (const auto& [id, g] : *hooks.given) {
      const auto it = std::find_if(plan->nodes.begin(), plan->nodes.end(),
                                   [&id = id](const PlannedNode& pn) { return pn.graph->id == id; });
      if (it == plan->nodes.end()) {
        err << "error: " << req.graph.string() << ": no node '" << id << "' to give values to\n";
        return kExitInvalid;
      }
      const auto i = static_cast<std::size_t>(it - plan->nodes.begin());
      given[i] = &g;
      salt[i] = g.salt;
    }
  eo.given = &given;
  eo.abandon = hooks.abandon;
  std::vector<std::string> keys;
  if (hooks.cache) {
    keys = node_keys(*plan, salt);
    eo.cache = hooks.cache;
    eo.keys = &keys;
  }
  if (hooks.on_node)
    eo.on_outputs = [&](std::size_t i, const std::map<std::string, DataPtr>& outs, const NodeResult& r) {
      NodeView v{r.id, r.type, outs, r.metrics, r.cached, {}};
      for (const auto& [port, sources] : plan->nodes[i].inputs) {
        v.inputs.push_back({port, {}});
        for (const auto& src : sources) v.inputs.back().second.push_back(plan->nodes[src.node].graph->id + "." + src.port);
      }
      hooks.on_node(v);
    };
  spdlog::info("running {} ({} nodes, {} jobs) into {}", req.graph.string(), plan->nodes.size(), jobs, out_dir.string());
  RunResult rr = execute(*plan, eo, staging);
  if (!rr.ok) {
    staging.discard();
    print_table(rr, out);
    err << "error: " << rr.error << "\n";
    return rr.cancelled ? kExitInterrupted : kExitFailed;
  }
  std::vector<fs::path> written;
  try {
    const fs::path report_path = out_dir / "run-report.json";
    const fs::path tmp = staging.stage(report_path);
    // Outputs are listed by where they will be; the report is staged last and committed with them.
    std::vector<fs::path> finals = staging.finals();
    finals.pop_back();
    {
      std::ofstream f(tmp);
      f << make_report(*plan, rr, *registry_, finals, jobs).dump(2) << "\n";
      if (!f) throw Error("cannot write " + report_path.string());
    }
    written = staging.commit();
  } catch (const Error& e) {
    staging.discard();
    err << "error: " << e.what() << "\n";
    return kExitFailed;
  }
  // Only now are a writer's files in place, so only now can its entry vouch for them.
  if (hooks.cache) remember(*plan, rr, *hooks.cache);
  print_table(rr, out);
  if (req.profile) print_profile(rr, out);
  spdlog::info("wrote {} files into {}", written.size(), out_dir.string());
  return kExitOk;
}

int Engine::recover(const fs::path& dir, std::ostream& out, std::ostream& err) {
  if (!fs::is_directory(dir)) {
    err << "error: " << dir.string() << ": not a folder\n";
    return kExitInvalid;
  }
  const Recovery r = engine::recover(dir);
  for (const auto& p : r.problems) err << "error: " << p << "\n";
  if (!r.problems.empty()) return kExitFailed;
  if (r.journals > 0)
    spdlog::warn("{}: a run was killed while putting its outputs in place; rolled back to the earlier outputs ({} put back, "
                 "{} of its files removed)", dir.string(), r.restored, r.removed);
  else if (r.removed + r.restored > 0)
    spdlog::info("{}: removed {} temporary files of runs that were killed", dir.string(), r.removed + r.restored);
  (void)out;
  return kExitOk;
}

std::vector<RoleBinding> Engine::roles(const RunRequest& req) {
  Diagnostics diag;
  Graph g = load_graph(req.graph, overrides(req), diag);
  std::unique_ptr<Plan> plan;
  if (diag.empty()) plan = make_plan(std::move(g), *registry_, PlanOptions{fs::current_path(), false}, diag);
  if (!diag.empty()) {
    std::string lines;
    for (const auto& l : diag.lines()) lines += (lines.empty() ? "" : "\n") + l;
    throw Error(lines);
  }
  std::vector<RoleBinding> out;
  for (const auto& pn : plan->nodes) {
    const NodeSpec& spec = pn.reg->spec;
    const std::string& id = pn.graph->id;
    for (const auto& p : spec.params)
      if (p.role)
        for (const auto& f : pn.input_files)
          if (f.param == p.name) out.push_back({*p.role, id, p.name, f.path, {}});
    for (const auto& p : spec.inputs)
      if (p.role)
        for (const auto& [port, sources] : pn.inputs)
          if (port == p.name && !sources.empty()) out.push_back({*p.role, id, p.name, {}, {}});
    for (const auto& p : spec.outputs)
      if (p.role) out.push_back({*p.role, id, p.name, {}, {}});
    for (const auto& m : spec.metric_roles) out.push_back({m.role, id, m.metric, {}, m});
  }
  std::stable_sort(out.begin(), out.end(), [](const RoleBinding& a, const RoleBinding& b) { return a.node < b.node; });
  return out;
}

int Engine::dot(const RunRequest& req, std::ostream& out, std::ostream& err) {
  Diagnostics diag;
  Graph g = load_graph(req.graph, overrides(req), diag);
  if (!diag.empty()) {
    print(diag, err);
    return kExitInvalid;
  }
  auto plan = make_plan(std::move(g), *registry_, PlanOptions{fs::current_path(), false}, diag);
  if (!diag.empty()) {
    print(diag, err);
    return kExitInvalid;
  }
  out << "digraph \"" << req.graph.stem().string() << "\" {\n  rankdir=LR;\n  node [shape=record, fontname=\"Helvetica\"];\n";
  for (std::size_t i = 0; i < plan->nodes.size(); ++i) {
    const auto& pn = plan->nodes[i];
    out << fmt::format("  n{} [label=\"{{{}|{}}}\"];\n", i, pn.graph->id, pn.graph->type);
  }
  for (std::size_t i = 0; i < plan->nodes.size(); ++i)
    for (const auto& [port, sources] : plan->nodes[i].inputs)
      for (const auto& s : sources) {
        std::string type;
        for (const auto& p : plan->nodes[s.node].reg->spec.outputs)
          if (p.name == s.port) type = p.type;
        out << fmt::format("  n{} -> n{} [label=\"{}→{} ({})\"];\n", s.node, i, s.port, port, type);
      }
  out << "}\n";
  return kExitOk;
}

int Engine::list_plugins(std::ostream& out, std::ostream& err) const {
  for (const auto& p : registry_->plugins())
    out << fmt::format("plugin {} {} — {}\n  library: {}\n", p->name, p->version, p->summary, p->library);
  out << "\n";
  std::size_t w = 0;
  for (const auto& [type, _] : registry_->nodes()) w = std::max(w, type.size());
  for (const auto& [type, rn] : registry_->nodes())
    out << fmt::format("{:<{}}  {}  [{}]\n", type, w, rn.spec.summary, rn.plugin ? rn.plugin->name : "engine");
  for (const auto& f : registry_->failures()) err << fmt::format("warning: plugin {} not loaded: {}\n", f.library, f.reason);
  return registry_->nodes().empty() ? kExitFailed : kExitOk;
}

}  // namespace cellmap::engine
