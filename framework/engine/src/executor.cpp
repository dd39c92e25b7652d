#include "executor.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "cellmap/context.hpp"
#include "monitor.hpp"

namespace cellmap::engine {

std::atomic<bool> g_cancel{false};

bool request_cancel() noexcept { return g_cancel.exchange(true); }
bool cancel_requested() noexcept { return g_cancel.load(); }

namespace {

using Clock = std::chrono::steady_clock;

struct Slot {
  std::map<std::string, DataPtr> outputs;
  std::atomic<double> progress{0};
  std::atomic<bool> running{false};
  Clock::time_point start;
  std::atomic<std::int64_t> peak{0};
  int remaining_deps = 0;
  int remaining_consumers = 0;
  std::vector<std::size_t> dependents;
  int last_printed_decile = 0;
  Clock::time_point last_print;
};

class NodeContext final : public Context {
 public:
  NodeContext(const PlannedNode& pn, std::vector<Slot>& slots, Slot& self, Staging& staging, int threads,
              NodeResult& result, std::mutex& metrics_mu)
      : pn_(pn), slots_(slots), self_(self), staging_(staging), threads_(threads), result_(result),
        metrics_mu_(metrics_mu) {}

  const std::string& node_id() const override { return pn_.graph->id; }
  spdlog::logger& log() override { return *spdlog::default_logger(); }
  int threads() const override { return threads_; }
  void metric(const std::string& name, MetricValue value) override {
    std::lock_guard<std::mutex> lock(metrics_mu_);
    for (auto& [k, v] : result_.metrics)
      if (k == name) { v = std::move(value); return; }
    result_.metrics.emplace_back(name, std::move(value));
  }
  void progress(double fraction) override {
    if (g_cancel.load(std::memory_order_relaxed)) throw Cancelled();
    self_.progress.store(std::clamp(fraction, 0.0, 1.0), std::memory_order_relaxed);
  }
  bool cancelled() const override { return g_cancel.load(std::memory_order_relaxed); }
  std::filesystem::path stage_file(const std::filesystem::path& final_path) override {
    return staging_.stage(final_path);
  }

 protected:
  std::vector<DataPtr> inputs_raw(const std::string& port) const override {
    std::vector<DataPtr> out;
    for (const auto& [name, sources] : pn_.inputs)
      if (name == port)
        for (const auto& s : sources) out.push_back(slots_[s.node].outputs.at(s.port));
    if (out.empty()) {
      bool declared = false;
      for (const auto& p : pn_.reg->spec.inputs) declared |= p.name == port;
      if (!declared) throw Error(fmt::format("the node asked for input '{}', which its spec does not declare", port));
    }
    return out;
  }
  void output_raw(const std::string& port, DataPtr value) override {
    const auto& outs = pn_.reg->spec.outputs;
    auto it = std::find_if(outs.begin(), outs.end(), [&](const PortSpec& p) { return p.name == port; });
    if (it == outs.end()) throw Error(fmt::format("the node published '{}', which its spec does not declare", port));
    if (!value) throw Error(fmt::format("the node published nothing (null) on '{}'", port));
    if (value->type_name() != it->type)
      throw Error(fmt::format("the node published {} on '{}', declared {}", value->type_name(), port, it->type));
    self_.outputs[port] = std::move(value);
  }

 private:
  const PlannedNode& pn_;
  std::vector<Slot>& slots_;
  Slot& self_;
  Staging& staging_;
  int threads_;
  NodeResult& result_;
  std::mutex& metrics_mu_;
};

std::string bar(double f, int width) {
  const int full = static_cast<int>(f * width + 0.5);
  std::string s;
  for (int i = 0; i < width; ++i) s += i < full ? "#" : ".";
  return s;
}

}  // namespace

RunResult execute(Plan& plan, const ExecOptions& opt, Staging& staging) {
  RunResult rr;
  const std::size_t n = plan.nodes.size();
  std::vector<Slot> slots(n);
  rr.nodes.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    rr.nodes[i].id = plan.nodes[i].graph->id;
    rr.nodes[i].type = plan.nodes[i].graph->type;
    for (const auto& [port, sources] : plan.nodes[i].inputs)
      for (const auto& s : sources) {
        slots[i].remaining_deps++;
        slots[s.node].dependents.push_back(i);
        slots[s.node].remaining_consumers++;
      }
  }

  std::mutex mu;
  std::condition_variable cv;
  std::deque<std::size_t> ready;
  for (auto i : plan.order)
    if (slots[i].remaining_deps == 0) ready.push_back(i);
  std::size_t finished = 0, running = 0, running_inner = 0;
  bool failed = false;
  // A sink (nothing consumes its outputs: a writer, an evaluation) ends a branch; the nodes the rest of the run
  // waits for should not give it half the threads. In the raw-depth pipeline robot.register and
  // robot.self_filter ran on one thread beside the map's writer: 191 + 137 ms, against 169 + ~70 ms on two
  // (bench_threads). A running sink is not counted against the nodes that start beside it, so for as long as
  // both run the process may use up to twice --jobs threads.
  const auto sink = [&](std::size_t k) { return slots[k].dependents.empty(); };
  std::mutex metrics_mu;
  std::mutex print_mu;
  bool bar_drawn = false;

  auto clear_bar = [&] {
    if (bar_drawn) {
      std::fputs("\r\033[K", stderr);
      bar_drawn = false;
    }
  };

  // The monitor's latest sample: nodes read it at start and end instead of opening /proc themselves, which
  // would cost more than a pass-through node.
  std::atomic<std::int64_t> last_rss{current_rss_bytes()};
  Monitor monitor(
      [&](std::int64_t rss) {
        last_rss.store(rss, std::memory_order_relaxed);
        for (auto& s : slots)
          if (s.running.load(std::memory_order_relaxed)) {
            auto p = s.peak.load(std::memory_order_relaxed);
            if (rss > p) s.peak.store(rss, std::memory_order_relaxed);
          }
      },
      [&] {
        std::lock_guard<std::mutex> lock(print_mu);
        const auto now = Clock::now();
        std::string line;
        for (std::size_t i = 0; i < n; ++i) {
          auto& s = slots[i];
          if (!s.running.load()) continue;
          const double secs = std::chrono::duration<double>(now - s.start).count();
          if (secs < 1.0) continue;
          const double f = s.progress.load();
          if (opt.tty) {
            line += fmt::format("{} [{}] {:3.0f}% {:.0f}s  ", rr.nodes[i].id, bar(f, 20), f * 100, secs);
          } else {
            const int decile = static_cast<int>(f * 10);
            if (decile > s.last_printed_decile || now - s.last_print > std::chrono::seconds(10)) {
              s.last_printed_decile = decile;
              s.last_print = now;
              spdlog::info("{}: {:.0f}% after {:.1f} s", rr.nodes[i].id, f * 100, secs);
            }
          }
        }
        if (opt.tty && !line.empty()) {
          std::fprintf(stderr, "\r\033[K%s", line.c_str());
          std::fflush(stderr);
          bar_drawn = true;
        }
      });

  const auto t0 = Clock::now();
  const double cpu0 = process_cpu_seconds();

  auto worker = [&] {
    std::unique_lock<std::mutex> lock(mu);
    for (;;) {
      cv.wait(lock, [&] { return failed || finished + running == n || !ready.empty() || g_cancel.load(); });
      if (failed || g_cancel.load() || ready.empty()) {
        if (failed || g_cancel.load() || finished + running == n) return;
        continue;
      }
      const std::size_t i = ready.front();
      ready.pop_front();
      ++running;
      if (!sink(i)) ++running_inner;
      std::size_t sharing = running_inner + (sink(i) ? 1 : 0);
      for (auto k : ready) sharing += sink(k) ? 0 : 1;
      const int threads = std::max<int>(1, opt.jobs / static_cast<int>(std::max<std::size_t>(1, sharing)));
      const bool overlapped = running > 1;
      for (std::size_t k = 0; k < n; ++k)
        if (k != i && slots[k].running.load()) rr.nodes[k].overlapped = true;
      auto& pn = plan.nodes[i];
      auto& res = rr.nodes[i];
      auto& slot = slots[i];
      res.threads = threads;
      res.overlapped = overlapped;
      slot.start = Clock::now();
      slot.last_print = slot.start;
      slot.running.store(true);
      lock.unlock();

      spdlog::info("{} ({}) started", res.id, res.type);
      slot.peak.store(last_rss.load(std::memory_order_relaxed));
      const double c0 = process_cpu_seconds();
      std::string err;
      bool cancelled = false;
      std::optional<NodeCache::Entry> hit;
      if (opt.cache && opt.keys) hit = opt.cache->find(res.id, (*opt.keys)[i]);
      if (hit) {
        slot.outputs = hit->outputs;
        res.metrics = hit->metrics;
        res.cached = true;
      } else try {
        NodeContext ctx(pn, slots, slot, staging, threads, res, metrics_mu);
        pn.instance->run(ctx);
        for (const auto& p : pn.reg->spec.outputs)
          if (!slot.outputs.count(p.name)) throw Error(fmt::format("the node did not publish its output '{}'", p.name));
      } catch (const Cancelled&) {
        cancelled = true;
        err = "interrupted";
      } catch (const Error& e) {
        err = e.where().known() ? e.where().str() + ": " + e.what() : e.what();
      } catch (const std::bad_alloc&) {
        err = "out of memory";
      } catch (const std::exception& e) {
        err = e.what();
      }
      slot.running.store(false);
      res.wall_s = std::chrono::duration<double>(Clock::now() - slot.start).count();
      res.cpu_s = process_cpu_seconds() - c0;
      res.peak_rss = std::max(slot.peak.load(), last_rss.load(std::memory_order_relaxed));
      res.ran = err.empty();
      {
        std::lock_guard<std::mutex> plock(print_mu);
        clear_bar();
      }
      if (err.empty()) {
        std::string summary;
        for (const auto& [port, v] : slot.outputs) {
          res.outputs.emplace_back(port, v->summary());
          summary += fmt::format("{}{}: {}", summary.empty() ? "" : "; ", port, v->summary());
        }
        spdlog::info("{} {} in {:.3f} s{}{}", res.id, hit ? "from the cache" : "done", res.wall_s,
                     summary.empty() ? "" : ": ", summary);
        if (opt.on_outputs) opt.on_outputs(i, slot.outputs, res);
      }

      lock.lock();
      --running;
      if (!sink(i)) --running_inner;
      ++finished;
      if (!err.empty()) {
        if (!failed) {
          failed = true;
          rr.cancelled = cancelled;
          const auto& g = *pn.graph;
          rr.error = cancelled ? "interrupted" :
                     fmt::format("node '{}' ({}, {}): {}", g.id, g.type, g.where.str(), err);
        }
      } else {
        if (opt.cache && opt.keys && !hit)
          rr.fresh.push_back({i, NodeCache::Entry{(*opt.keys)[i], slot.outputs, res.metrics, {}}});
        // Release inputs no one else needs, so a long chain holds at most what is still to be consumed.
        for (const auto& [port, sources] : pn.inputs)
          for (const auto& s : sources)
            if (--slots[s.node].remaining_consumers == 0) slots[s.node].outputs.clear();
        for (auto d : slot.dependents)
          if (--slots[d].remaining_deps == 0) ready.push_back(d);
        if (slot.remaining_consumers == 0) slot.outputs.clear();
      }
      cv.notify_all();
    }
  };

  const int workers = std::max(1, std::min<int>(opt.jobs, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();

  rr.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  rr.cpu_s = process_cpu_seconds() - cpu0;
  rr.peak_rss = peak_rss_bytes();
  if (g_cancel.load() && !failed) {
    failed = true;
    rr.cancelled = true;
    rr.error = "interrupted";
  }
  rr.ok = !failed && finished == n;
  if (!rr.ok && rr.error.empty()) rr.error = "the run stopped before every node ran";
  return rr;
}

}  // namespace cellmap::engine
