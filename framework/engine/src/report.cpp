#include "report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <thread>

namespace fs = std::filesystem;

namespace cellmap::engine {

nlohmann::json metric_json(const MetricValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

namespace {
std::int64_t size_of(const fs::path& p) {
  std::error_code ec;
  if (fs::is_regular_file(p, ec)) return static_cast<std::int64_t>(fs::file_size(p, ec));
  std::int64_t total = 0;
  if (fs::is_directory(p, ec))
    for (const auto& e : fs::recursive_directory_iterator(p, ec))
      if (e.is_regular_file(ec)) total += static_cast<std::int64_t>(e.file_size(ec));
  return total;
}
}  // namespace

nlohmann::json make_report(const Plan& plan, const RunResult& rr, const EngineRegistry& reg,
                           const std::vector<fs::path>& outputs, int jobs) {
  using nlohmann::json;
  json j;
  j["cellmap_version"] = CELLMAP_VERSION;
  j["status"] = rr.ok ? "ok" : "failed";
  j["graph"] = {{"file", plan.graph.file.string()}, {"hash", plan.graph.hash()}};
  json files = json::array();
  for (const auto& f : plan.graph.files) files.push_back({{"path", f.string()}, {"bytes", size_of(f)}});
  j["graph"]["files"] = files;
  j["params"] = plan.graph.params;
  json plugins = json::array();
  for (const auto& p : reg.plugins())
    plugins.push_back({{"name", p->name}, {"version", p->version}, {"library", p->library}, {"fingerprint", p->fingerprint}});
  j["plugins"] = plugins;
  json inputs = json::array();
  for (const auto& pn : plan.nodes)
    for (const auto& f : pn.input_files)
      inputs.push_back({{"node", pn.graph->id}, {"param", f.param}, {"path", f.path.string()}, {"bytes", size_of(f.path)}});
  j["inputs"] = inputs;
  json outs = json::array();
  for (const auto& f : outputs) outs.push_back({{"path", f.string()}, {"bytes", size_of(f)}});
  j["outputs"] = outs;
  json nodes = json::array();
  json metrics = json::object();
  for (const auto& r : rr.nodes) {
    json m = json::object();
    for (const auto& [k, v] : r.metrics) {
      m[k] = metric_json(v);
      metrics[r.id + "." + k] = metric_json(v);
    }
    json o = json::object();
    for (const auto& [k, v] : r.outputs) o[k] = v;
    nodes.push_back({{"id", r.id}, {"type", r.type}, {"ran", r.ran}, {"cached", r.cached}, {"live", r.live}, {"wall_s", r.wall_s}, {"cpu_s", r.cpu_s},
                     {"peak_rss_bytes", r.peak_rss}, {"threads", r.threads}, {"overlapped", r.overlapped},
                     {"outputs", o}, {"metrics", m}});
  }
  j["nodes"] = nodes;
  j["metrics"] = metrics;
  j["total"] = {{"wall_s", rr.wall_s}, {"cpu_s", rr.cpu_s}, {"peak_rss_bytes", rr.peak_rss}, {"jobs", jobs},
                {"cores", std::thread::hardware_concurrency()}};
  return j;
}

void print_table(const RunResult& rr, std::ostream& out) {
  std::size_t w = 4;
  for (const auto& r : rr.nodes) w = std::max(w, r.id.size() + r.type.size() + 3);
  out << fmt::format("{:<{}} {:>9} {:>9} {:>10} {:>4}\n", "node", w, "wall s", "cpu s", "peak MiB", "thr");
  for (const auto& r : rr.nodes)
    out << fmt::format("{:<{}} {:>9.3f} {:>9.3f} {:>10.1f} {:>4}{}\n", r.id + " (" + r.type + ")", w, r.wall_s,
                       r.cpu_s, r.peak_rss / 1048576.0, r.threads, !r.ran ? "  (not run)" : r.live ? "  (live)" : r.cached ? "  (cached)" : "");
  out << fmt::format("{:<{}} {:>9.3f} {:>9.3f} {:>10.1f}\n", "total", w, rr.wall_s, rr.cpu_s, rr.peak_rss / 1048576.0);
}

void print_profile(const RunResult& rr, std::ostream& out) {
  std::vector<const NodeResult*> order;
  for (const auto& r : rr.nodes)
    if (r.ran) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const NodeResult* a, const NodeResult* b) { return a->wall_s > b->wall_s; });
  std::size_t w = 5;
  for (const auto* r : order) w = std::max(w, r->id.size() + r->type.size() + 3);
  const auto share = [](double part, double whole) { return whole > 0 ? 100.0 * part / whole : 0.0; };
  out << fmt::format("profile: {:.3f} s wall, {:.3f} s cpu, peak {:.1f} MiB; nodes by wall time, phases below a node "
                     "as a share of its time\n",
                     rr.wall_s, rr.cpu_s, rr.peak_rss / 1048576.0);
  out << fmt::format("{:<{}} {:>9} {:>6} {:>9} {:>4}\n", "node", w, "wall s", "share", "cpu/wall", "thr");
  for (const auto* r : order) {
    out << fmt::format("{:<{}} {:>9.3f} {:>5.0f}% {:>9.2f} {:>4}{}\n", r->id + " (" + r->type + ")", w, r->wall_s,
                       share(r->wall_s, rr.wall_s), r->wall_s > 0 ? r->cpu_s / r->wall_s : 0.0, r->threads,
                       r->overlapped ? "  (overlapped)" : "");
    for (const auto& [k, v] : r->metrics) {
      const auto* s = std::get_if<double>(&v);
      if (!s || k.rfind("phase.", 0) != 0 || k.size() < 9 || k.compare(k.size() - 2, 2, "_s") != 0) continue;
      out << fmt::format("  {:<{}} {:>9.3f} {:>5.0f}%\n", k.substr(6, k.size() - 8), w - 2, *s, share(*s, r->wall_s));
    }
  }
}

}  // namespace cellmap::engine
