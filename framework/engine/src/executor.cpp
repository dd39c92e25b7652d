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

// The run is to stop: the process was interrupted, or the caller abandoned the run (RunHooks::abandon).
bool stopping(const std::atomic<bool>* abandon) {
  return g_cancel.load(std::memory_order_relaxed) || (abandon && abandon->load(std::memory_order_relaxed));
}

bool cacheable_node(const PlannedNode& pn) {
  return pn.reg->spec.liveness != Liveness::LiveSource || pn.reg->spec.live_origin == LiveOrigin::Files;
}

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
              NodeResult& result, std::mutex& metrics_mu, const std::atomic<bool>* abandon)
      : pn_(pn), slots_(slots), self_(self), staging_(staging), threads_(threads), result_(result),
        metrics_mu_(metrics_mu), abandon_(abandon) {}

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
    if (stopping(abandon_)) throw Cancelled();
    self_.progress.store(std::clamp(fraction, 0.0, 1.0), std::memory_order_relaxed);
  }
  bool cancelled() const override { return stopping(abandon_); }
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
  const std::atomic<bool>* abandon_;
};

std::string bar(double f, int width) {
  const int full = static_cast<int>(f * width + 0.5);
  std::string s;
  for (int i = 0; i < width; ++i) s += i < full ? "#" : ".";
  return s;
}

// One run of a plan: every node's slot, the queue of nodes whose inputs are ready, and the workers that drain it.
class Run {
 public:
  Run(Plan& plan, const ExecOptions& opt, Staging& staging)
      : plan_(plan), opt_(opt), staging_(staging), n_(plan.nodes.size()), slots_(n_), last_rss_(current_rss_bytes()) {
    rr_.nodes.resize(n_);
    wire();
  }

  RunResult go() {
    const auto t0 = Clock::now();
    const double cpu0 = process_cpu_seconds();
    {
      Monitor monitor([this](std::int64_t rss) { sample(rss); }, [this] { print_progress(); });
      const int workers = std::max(1, std::min<int>(opt_.jobs, static_cast<int>(n_)));
      std::vector<std::thread> pool;
      for (int w = 0; w < workers; ++w) pool.emplace_back([this] { work(); });
      for (auto& t : pool) t.join();
    }
    rr_.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    rr_.cpu_s = process_cpu_seconds() - cpu0;
    rr_.peak_rss = peak_rss_bytes();
    if (stopping() && !failed_) {
      failed_ = true;
      rr_.cancelled = true;
      rr_.error = stop_reason();
    }
    rr_.ok = !failed_ && finished_ == n_;
    if (!rr_.ok && rr_.error.empty()) rr_.error = "the run stopped before every node ran";
    return std::move(rr_);
  }

 private:
  bool stopping() const { return engine::stopping(opt_.abandon); }
  const char* stop_reason() const { return g_cancel.load() ? "interrupted" : "abandoned"; }

  // Who waits for whom: each node's count of inputs still to come, and of consumers still to read its outputs.
  void wire() {
    for (std::size_t i = 0; i < n_; ++i) {
      rr_.nodes[i].id = plan_.nodes[i].graph->id;
      rr_.nodes[i].type = plan_.nodes[i].graph->type;
      for (const auto& [port, sources] : plan_.nodes[i].inputs)
        for (const auto& s : sources) {
          slots_[i].remaining_deps++;
          slots_[s.node].dependents.push_back(i);
          slots_[s.node].remaining_consumers++;
        }
    }
    for (auto i : plan_.order)
      if (slots_[i].remaining_deps == 0) ready_.push_back(i);
  }

  // A sink (nothing consumes its outputs: a writer, an evaluation) ends a branch; the nodes the rest of the run
  // waits for should not give it half the threads. In the raw-depth pipeline robot.register and
  // robot.self_filter ran on one thread beside the map's writer: 191 + 137 ms, against 169 + ~70 ms on two
  // (bench_threads). A running sink is not counted against the nodes that start beside it, so for as long as
  // both run the process may use up to twice --jobs threads.
  bool sink(std::size_t k) const { return slots_[k].dependents.empty(); }

  // The monitor's latest sample: nodes read it at start and end instead of opening /proc themselves, which
  // would cost more than a pass-through node.
  void sample(std::int64_t rss) {
    last_rss_.store(rss, std::memory_order_relaxed);
    for (auto& s : slots_)
      if (s.running.load(std::memory_order_relaxed)) {
        auto p = s.peak.load(std::memory_order_relaxed);
        if (rss > p) s.peak.store(rss, std::memory_order_relaxed);
      }
  }

  void print_progress() {
    std::lock_guard<std::mutex> lock(print_mu_);
    const auto now = Clock::now();
    std::string line;
    for (std::size_t i = 0; i < n_; ++i) {
      auto& s = slots_[i];
      if (!s.running.load()) continue;
      const double secs = std::chrono::duration<double>(now - s.start).count();
      if (secs < 1.0) continue;
      const double f = s.progress.load();
      if (opt_.tty) {
        line += fmt::format("{} [{}] {:3.0f}% {:.0f}s  ", rr_.nodes[i].id, bar(f, 20), f * 100, secs);
      } else {
        const int decile = static_cast<int>(f * 10);
        if (decile > s.last_printed_decile || now - s.last_print > std::chrono::seconds(10)) {
          s.last_printed_decile = decile;
          s.last_print = now;
          spdlog::info("{}: {:.0f}% after {:.1f} s", rr_.nodes[i].id, f * 100, secs);
        }
      }
    }
    if (opt_.tty && !line.empty()) {
      std::fprintf(stderr, "\r\033[K%s", line.c_str());
      std::fflush(stderr);
      bar_drawn_ = true;
    }
  }

  void clear_bar() {
    std::lock_guard<std::mutex> lock(print_mu_);
    if (bar_drawn_) {
      std::fputs("\r\033[K", stderr);
      bar_drawn_ = false;
    }
  }

  void work() {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      cv_.wait(lock, [&] { return failed_ || finished_ + running_ == n_ || !ready_.empty() || stopping(); });
      if (failed_ || stopping() || ready_.empty()) {
        if (failed_ || stopping() || finished_ + running_ == n_) return;
        continue;
      }
      const std::size_t i = ready_.front();
      ready_.pop_front();
      start(i);
      lock.unlock();
      bool cancelled = false, hit = false;
      const std::string err = run_node(i, cancelled, hit);
      lock.lock();
      finish(i, err, cancelled, hit);
      cv_.notify_all();
    }
  }

  // Under the lock: node i takes its share of the threads and its slot starts the clock.
  void start(std::size_t i) {
    ++running_;
    if (!sink(i)) ++running_inner_;
    std::size_t sharing = running_inner_ + (sink(i) ? 1 : 0);
    for (auto k : ready_) sharing += sink(k) ? 0 : 1;
    auto& res = rr_.nodes[i];
    res.threads = std::max<int>(1, opt_.jobs / static_cast<int>(std::max<std::size_t>(1, sharing)));
    res.overlapped = running_ > 1;
    for (std::size_t k = 0; k < n_; ++k)
      if (k != i && slots_[k].running.load()) rr_.nodes[k].overlapped = true;
    auto& slot = slots_[i];
    slot.start = Clock::now();
    slot.last_print = slot.start;
    slot.running.store(true);
  }

  // Outside the lock: the node's outputs from the cache or from running it; "" or why it failed.
  std::string run_node(std::size_t i, bool& cancelled, bool& from_cache) {
    auto& pn = plan_.nodes[i];
    auto& res = rr_.nodes[i];
    auto& slot = slots_[i];
    spdlog::info("{} ({}) started", res.id, res.type);
    slot.peak.store(last_rss_.load(std::memory_order_relaxed));
    const double c0 = process_cpu_seconds();
    std::string err;
    std::optional<NodeCache::Entry> hit;
    const GivenNode* given = nullptr;
    if (opt_.given)
      if (auto it = opt_.given->find(i); it != opt_.given->end()) given = it->second;
    // A live source's values come from outside (a headset), never from its parameters: never a cache hit; one
    // replaying files is a function of them.
    const bool cacheable = cacheable_node(pn);
    if (opt_.cache && opt_.keys && !given && cacheable) hit = opt_.cache->find(res.id, (*opt_.keys)[i]);
    if (given) {
      slot.outputs = given->outputs;
      res.metrics = given->metrics;
      res.live = true;
      for (const auto& p : pn.reg->spec.outputs)
        if (!slot.outputs.count(p.name)) err = fmt::format("the live node has no value for its output '{}' yet", p.name);
    } else if (hit) {
      slot.outputs = hit->outputs;
      res.metrics = hit->metrics;
      res.cached = true;
    } else try {
      NodeContext ctx(pn, slots_, slot, staging_, res.threads, res, metrics_mu_, opt_.abandon);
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
    from_cache = hit.has_value() || given;
    slot.running.store(false);
    res.wall_s = std::chrono::duration<double>(Clock::now() - slot.start).count();
    res.cpu_s = process_cpu_seconds() - c0;
    res.peak_rss = std::max(slot.peak.load(), last_rss_.load(std::memory_order_relaxed));
    res.ran = err.empty();
    clear_bar();
    if (err.empty()) {
      std::string summary;
      for (const auto& [port, v] : slot.outputs) {
        res.outputs.emplace_back(port, v->summary());
        summary += fmt::format("{}{}: {}", summary.empty() ? "" : "; ", port, v->summary());
      }
      spdlog::info("{} {} in {:.3f} s{}{}", res.id, res.live ? "given" : from_cache ? "from the cache" : "done", res.wall_s,
                   summary.empty() ? "" : ": ", summary);
      if (opt_.on_outputs) opt_.on_outputs(i, slot.outputs, res);
    }
    return err;
  }

  // Under the lock: the first failure becomes the run's error; a success frees what no one still needs and
  // readies the nodes it was the last input of.
  void finish(std::size_t i, const std::string& err, bool cancelled, bool from_cache) {
    auto& pn = plan_.nodes[i];
    auto& slot = slots_[i];
    --running_;
    if (!sink(i)) --running_inner_;
    ++finished_;
    if (!err.empty()) {
      if (!failed_) {
        failed_ = true;
        rr_.cancelled = cancelled;
        const auto& g = *pn.graph;
        rr_.error = cancelled ? stop_reason() : fmt::format("node '{}' ({}, {}): {}", g.id, g.type, g.where.str(), err);
      }
      return;
    }
    if (opt_.cache && opt_.keys && !from_cache && cacheable_node(pn))
      rr_.fresh.push_back({i, NodeCache::Entry{(*opt_.keys)[i], slot.outputs, rr_.nodes[i].metrics, {}}});
    // Release inputs no one else needs, so a long chain holds at most what is still to be consumed.
    for (const auto& [port, sources] : pn.inputs)
      for (const auto& s : sources)
        if (--slots_[s.node].remaining_consumers == 0) slots_[s.node].outputs.clear();
    for (auto d : slot.dependents)
      if (--slots_[d].remaining_deps == 0) ready_.push_back(d);
    if (slot.remaining_consumers == 0) slot.outputs.clear();
  }

  Plan& plan_;
  const ExecOptions& opt_;
  Staging& staging_;
  const std::size_t n_;
  std::vector<Slot> slots_;
  RunResult rr_;
  std::mutex mu_;  // the queue, the counts below and the run's error
  std::condition_variable cv_;
  std::deque<std::size_t> ready_;
  std::size_t finished_ = 0, running_ = 0, running_inner_ = 0;
  bool failed_ = false;
  std::mutex metrics_mu_;
  std::mutex print_mu_;
  bool bar_drawn_ = false;
  std::atomic<std::int64_t> last_rss_;
};

}  // namespace

RunResult execute(Plan& plan, const ExecOptions& opt, Staging& staging) { return Run(plan, opt, staging).go(); }

}  // namespace cellmap::engine
