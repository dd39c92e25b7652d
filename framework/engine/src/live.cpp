#include "cellmap/engine/live.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "cellmap/context.hpp"
#include "executor.hpp"
#include "graph.hpp"
#include "plan.hpp"
#include "registry.hpp"

namespace cellmap::engine {

namespace {

using Clock = std::chrono::steady_clock;
using Metrics = std::vector<std::pair<std::string, MetricValue>>;

void set_metric(Metrics& m, const std::string& name, MetricValue v) {
  for (auto& [k, old] : m)
    if (k == name) { old = std::move(v); return; }
  m.emplace_back(name, std::move(v));
}

// What a live node sees of the engine. The source's inputs are none (the constructor checks); a per-frame node's
// inputs are the source's value it is integrating.
class LiveContext final : public Context {
 public:
  LiveContext(const PlannedNode& pn, int threads, std::mutex& mu, const std::atomic<bool>& stop,
              const std::atomic<bool>* end = nullptr)
      : pn_(pn), threads_(threads), mu_(mu), stop_(stop), end_(end) {}

  const std::string& node_id() const override { return pn_.graph->id; }
  spdlog::logger& log() override { return *spdlog::default_logger(); }
  int threads() const override { return threads_; }
  void set_threads(int n) { threads_ = n; }
  void metric(const std::string& name, MetricValue value) override {
    std::lock_guard<std::mutex> lock(mu_);
    set_metric(metrics, name, std::move(value));
  }
  void progress(double) override {
    if (cancelled()) throw Cancelled();
  }
  bool cancelled() const override { return g_cancel.load() || stop_.load() || (end_ && end_->load()); }
  void set_end(const std::atomic<bool>* end) { end_ = end; }
  std::filesystem::path stage_file(const std::filesystem::path& final_path) override {
    throw Error(fmt::format("a live node writes {} in place: a staged file of a walk would only appear at its end",
                            final_path.string()));
  }

  Metrics metrics;                         // under mu
  std::map<std::string, DataPtr> outputs;  // what output() published, under mu
  std::function<void(const std::string&, DataPtr)> on_emit;
  std::map<std::string, DataPtr> fed;      // a per-frame node's inputs: port -> the value it integrates
  std::map<std::string, DataPtr> emitted;  // a per-frame node's delta of its latest add(), by port

 protected:
  std::vector<DataPtr> inputs_raw(const std::string& port) const override {
    auto it = fed.find(port);
    if (it == fed.end()) return {};
    return {it->second};
  }
  void output_raw(const std::string& port, DataPtr value) override {
    check(port, value);
    std::lock_guard<std::mutex> lock(mu_);
    outputs[port] = std::move(value);
  }
  void emit_raw(const std::string& port, DataPtr value) override {
    check(port, value);
    if (on_emit) on_emit(port, std::move(value));
  }

 private:
  void check(const std::string& port, const DataPtr& value) const {
    const auto& outs = pn_.reg->spec.outputs;
    auto it = std::find_if(outs.begin(), outs.end(), [&](const PortSpec& p) { return p.name == port; });
    if (it == outs.end()) throw Error(fmt::format("the node published '{}', which its spec does not declare", port));
    if (!value) throw Error(fmt::format("the node published nothing (null) on '{}'", port));
    if (value->type_name() != it->type)
      throw Error(fmt::format("the node published {} on '{}', declared {}", value->type_name(), port, it->type));
  }

  const PlannedNode& pn_;
  int threads_;
  std::mutex& mu_;
  const std::atomic<bool>& stop_;
  const std::atomic<bool>* end_;  // the source's: the person ended the walk; a snapshot's: the walk is over
};

std::string error_line(const PlannedNode& pn, const std::exception& e) {
  std::string what = e.what();
  if (const auto* ce = dynamic_cast<const Error*>(&e); ce && ce->where().known()) what = ce->where().str() + ": " + what;
  return fmt::format("node '{}' ({}, {}): {}", pn.graph->id, pn.graph->type, pn.graph->where.str(), what);
}

}  // namespace

struct LiveRun::Impl {
  std::unique_ptr<Plan> plan;
  std::size_t source = 0;
  struct PerFrame {
    std::size_t node;
    FrameNode* frames;
    struct Wire {
      std::string port;
      std::size_t from;  // plan index: the source, or a per-frame node before it
      std::string from_port;
    };
    std::vector<Wire> wires;
    bool tail = true;  // no per-frame node reads it: its deltas go to the on_delta hook
    std::unique_ptr<LiveContext> ctx;       // add()'s, on the frame thread
    std::unique_ptr<LiveContext> snap_ctx;  // snapshot()'s, on the pass's thread
  };
  std::vector<PerFrame> per_frame;  // in plan order
  std::map<std::size_t, std::size_t> per_frame_at;  // plan index -> its place in per_frame
  int jobs = 2;
  std::function<void(const std::string&, const std::map<std::string, DataPtr>&, std::size_t)> on_delta;

  std::atomic<bool> stop{false};
  std::atomic<bool> end{false};
  std::atomic<bool> over{false};  // end, or the source returned: the passes before the last are superseded
  mutable std::mutex mu;  // everything below
  mutable std::condition_variable cv;
  std::unique_ptr<LiveContext> source_ctx;
  std::map<std::string, DataPtr> latest;      // the source's newest emitted value per port
  std::map<std::string, DataPtr> integrated;  // the value the per-frame nodes last took in; under mu
  std::size_t emitted = 0, taken = 0;
  std::vector<Clock::time_point> arrival;  // of each emitted value
  std::vector<double> add_ms;               // each add() round
  std::mutex snap_mu;    // snapshots, one at a time; they run beside add() rounds (FrameNode says so)
  LiveStatus st;
  std::thread source_thread, frame_thread;

  void run_source();
  void run_frames();
  void fail(const std::string& line) {
    std::lock_guard<std::mutex> lock(mu);
    if (st.error.empty()) st.error = line;
    st.source_done = st.ended = true;
    stop = true;
    cv.notify_all();
  }
};

namespace {

std::unique_ptr<Plan> plan_graph(const EngineRegistry& registry, const RunRequest& req,
                                 const std::vector<std::pair<std::string, std::string>>& sets,
                                 const std::filesystem::path& out_dir) {
  Diagnostics diag;
  std::vector<Override> o;
  for (const auto& [k, v] : sets) o.push_back({k, v});
  Graph g = load_graph(req.graph, o, diag);
  std::unique_ptr<Plan> plan;
  if (diag.empty()) plan = make_plan(std::move(g), registry, PlanOptions{out_dir, true}, diag);
  if (!diag.empty()) {
    std::string lines;
    for (const auto& l : diag.lines()) lines += (lines.empty() ? "" : "\n") + l;
    throw GraphInvalid(lines);
  }
  return plan;
}

bool is_live_source(const PlannedNode& pn) { return pn.reg->spec.liveness == Liveness::LiveSource; }
bool has_live_source(const Plan& plan) { return std::any_of(plan.nodes.begin(), plan.nodes.end(), is_live_source); }
const PlannedNode& live_source_node(const Plan& plan) {
  return *std::find_if(plan.nodes.begin(), plan.nodes.end(), is_live_source);
}

// The loaded node types a live run can follow, from the plugins' own specs: "a, b, c".
std::string live_source_types(const EngineRegistry& registry) {
  std::string out;
  for (const auto& [type, node] : registry.nodes())
    if (node.spec.liveness == Liveness::LiveSource) out += (out.empty() ? "" : ", ") + type;
  return out.empty() ? "none of the loaded plugins has one" : out;
}

}  // namespace

LiveRun::LiveRun(Engine& engine, const RunRequest& req, const std::vector<std::pair<std::string, std::string>>& source_sets)
    : impl_(std::make_unique<Impl>()) {
  auto& im = *impl_;
  const std::filesystem::path out_dir = output_folder(req);
  im.plan = plan_graph(*engine.registry_, req, req.sets, out_dir);
  if (!source_sets.empty() && has_live_source(*im.plan)) {
    for (const auto& [name, value] : source_sets)
      if (!im.plan->graph.params.count(name))
        throw Error(fmt::format("{}: no parameter '{}' for its live source '{}' ({})", req.graph.string(), name,
                                live_source_node(*im.plan).graph->id, live_source_node(*im.plan).graph->type));
    auto sets = source_sets;
    sets.insert(sets.end(), req.sets.begin(), req.sets.end());
    im.plan = plan_graph(*engine.registry_, req, sets, out_dir);
  }
  im.jobs = req.jobs > 0 ? req.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const auto& nodes = im.plan->nodes;
  std::vector<std::size_t> sources;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (is_live_source(nodes[i])) sources.push_back(i);
  const std::string graph = req.graph.string();
  if (sources.empty())
    throw Error(fmt::format("{}: no live source ({}): a live run follows one", graph,
                            live_source_types(*engine.registry_)));
  if (sources.size() > 1)
    throw Error(fmt::format("{}: two live sources, '{}' and '{}': a live run follows one", graph,
                            nodes[sources[0]].graph->id, nodes[sources[1]].graph->id));
  im.source = sources[0];
  const auto& src = nodes[im.source];
  for (const auto& [port, wires] : src.inputs)
    if (!wires.empty())
      throw Error(fmt::format("{}: live source '{}' has its input '{}' wired: a live source starts the walk's data",
                              graph, src.graph->id, port));
  // A per-frame node takes part when every wire into it comes from the source or from a per-frame node that
  // takes part; fed by anything else it runs on the schedule as any node does.
  for (const std::size_t i : im.plan->order) {
    const auto& pn = nodes[i];
    if (pn.reg->spec.liveness != Liveness::PerFrame) continue;
    Impl::PerFrame pf{i, dynamic_cast<FrameNode*>(pn.instance.get()), {}, true, nullptr, nullptr};
    bool fed = !pn.inputs.empty();
    for (const auto& [port, wires] : pn.inputs)
      for (const auto& w : wires) {
        fed = fed && (w.node == im.source || im.per_frame_at.count(w.node));
        pf.wires.push_back({port, w.node, w.port});
      }
    if (!fed) continue;
    if (!pf.frames)
      throw Error(fmt::format("node type {} declares per_frame() but does not implement FrameNode", pn.graph->type));
    pf.ctx = std::make_unique<LiveContext>(pn, 1, im.mu, im.stop);
    pf.snap_ctx = std::make_unique<LiveContext>(pn, im.jobs, im.mu, im.stop);
    auto* ctx = pf.ctx.get();
    pf.ctx->on_emit = [ctx](const std::string& port, DataPtr v) { ctx->emitted[port] = std::move(v); };
    for (const auto& w : pf.wires)
      if (w.from != im.source) im.per_frame[im.per_frame_at.at(w.from)].tail = false;
    im.per_frame_at[i] = im.per_frame.size();
    im.per_frame.push_back(std::move(pf));
    im.st.per_frame.push_back(pn.graph->id);
  }
  im.st.source = src.graph->id;
  im.source_ctx = std::make_unique<LiveContext>(src, 1, im.mu, im.stop, &im.end);
  im.source_ctx->on_emit = [&im](const std::string& port, DataPtr v) {
    std::lock_guard<std::mutex> lock(im.mu);
    im.latest[port] = std::move(v);
    ++im.emitted;
    im.arrival.push_back(Clock::now());
    im.st.emitted = im.emitted;
    im.cv.notify_all();
  };
}

LiveRun::~LiveRun() {
  impl_->stop = true;
  impl_->cv.notify_all();
  if (impl_->source_thread.joinable()) impl_->source_thread.join();
  if (impl_->frame_thread.joinable()) impl_->frame_thread.join();
}

void LiveRun::on_delta(std::function<void(const std::string&, const std::map<std::string, DataPtr>&, std::size_t)> f) {
  impl_->on_delta = std::move(f);
}

void LiveRun::start() {
  impl_->source_thread = std::thread([this] { impl_->run_source(); });
  impl_->frame_thread = std::thread([this] { impl_->run_frames(); });
}

void LiveRun::Impl::run_source() {
  const auto& pn = plan->nodes[source];
  try {
    spdlog::info("{} ({}) started: the live source", pn.graph->id, pn.graph->type);
    pn.instance->run(*source_ctx);
    std::lock_guard<std::mutex> lock(mu);
    for (const auto& p : pn.reg->spec.outputs)
      if (!source_ctx->outputs.count(p.name))
        throw Error(fmt::format("the node did not publish its output '{}'", p.name));
    // The final value may differ from the last one emitted (a last frame only the end completes): it is the one
    // the last snapshot must hold.
    if (source_ctx->outputs != latest) {
      latest = source_ctx->outputs;
      ++emitted;
      arrival.push_back(Clock::now());
      st.emitted = emitted;
    }
    st.source_done = true;
    over = true;
    cv.notify_all();
  } catch (const Cancelled&) {
    fail(end.load() && !g_cancel.load() ? "the walk was ended before any frame came" : "interrupted");
  } catch (const std::exception& e) {
    fail(error_line(pn, e));
  }
}

void LiveRun::Impl::run_frames() {
  try {
    for (auto& pf : per_frame) pf.frames->begin(*pf.ctx);
  } catch (const std::exception& e) {
    fail(error_line(plan->nodes[per_frame.front().node], e));
    return;
  }
  for (;;) {
    std::map<std::string, DataPtr> value;
    std::size_t version = 0;
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return stop.load() || emitted > taken || st.source_done; });
      if (!st.error.empty() || (stop.load() && emitted == taken)) return;
      if (emitted == taken) {  // the source is done and everything it gave is in
        st.ended = true;
        cv.notify_all();
        return;
      }
      value = latest;
      version = emitted;
    }
    std::size_t failed = per_frame.size();
    Clock::time_point t0;
    try {
      t0 = Clock::now();
      for (std::size_t k = 0; k < per_frame.size(); ++k) {
        failed = k;
        auto& pf = per_frame[k];
        pf.ctx->emitted.clear();
        // Fed by the source: its value so far; by a per-frame node: that node's delta of this round, and nothing
        // new when it emitted none.
        bool fresh = true;
        for (const auto& w : pf.wires) {
          if (w.from == source) {
            pf.ctx->fed[w.port] = value.at(w.from_port);
            continue;
          }
          const auto& up = per_frame[per_frame_at.at(w.from)].ctx->emitted;
          auto it = up.find(w.from_port);
          if (it == up.end()) fresh = false;
          else pf.ctx->fed[w.port] = it->second;
        }
        if (!fresh) continue;
        // On one thread (the context's): a frame is small, and the scheduled pass running beside it has the cores.
        pf.frames->add(*pf.ctx);
      }
      if (on_delta)
        for (auto& pf : per_frame)
          if (pf.tail && !pf.ctx->emitted.empty()) on_delta(plan->nodes[pf.node].graph->id, pf.ctx->emitted, version);
    } catch (const std::exception& e) {
      fail(failed < per_frame.size() ? error_line(plan->nodes[per_frame[failed].node], e) : e.what());
      return;
    }
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    // Under the lock: a snapshot copies it on the pass's thread (assigned outside, a snapshot once copied a map
    // half assigned and the pass died on "map::at" 1,850 frames into a walk).
    std::lock_guard<std::mutex> lock(mu);
    integrated = std::move(value);
    taken = version;
    st.integrated = version;
    ++st.rounds;
    st.last_add_ms = ms;
    st.max_add_ms = std::max(st.max_add_ms, ms);
    add_ms.push_back(ms);
    cv.notify_all();
  }
}

std::vector<Clock::time_point> LiveRun::arrivals(std::size_t from, std::size_t to) const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  const auto& a = impl_->arrival;
  to = std::min(to, a.size());
  if (from >= to) return {};
  return {a.begin() + static_cast<std::ptrdiff_t>(from), a.begin() + static_cast<std::ptrdiff_t>(to)};
}

void LiveRun::end_walk() {
  impl_->end = true;
  impl_->over = true;
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->st.end_asked = true;
  impl_->cv.notify_all();
}

const std::atomic<bool>& LiveRun::walk_over() const { return impl_->over; }

LiveStatus LiveRun::status() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  LiveStatus st = impl_->st;
  if (!impl_->add_ms.empty()) {
    std::vector<double> v = impl_->add_ms;
    std::sort(v.begin(), v.end());
    st.median_add_ms = v[v.size() / 2];
    st.p95_add_ms = v[std::min(v.size() - 1, static_cast<std::size_t>(0.95 * (v.size() - 1) + 0.5))];
  }
  return st;
}

void LiveRun::wait(std::size_t integrated, std::chrono::milliseconds timeout) const {
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->cv.wait_for(lock, timeout, [&] { return impl_->st.integrated > integrated || impl_->st.ended; });
}

std::map<std::string, GivenNode> LiveRun::snapshot(bool* is_last) {
  auto& im = *impl_;
  // Not one at a time with the frame thread's rounds: a snapshot that refits the whole walk would hold the frames
  // (and the page's marks) back.
  std::lock_guard<std::mutex> snapshots(im.snap_mu);
  std::map<std::string, GivenNode> out;
  bool last = false;
  std::string salt;
  {
    std::lock_guard<std::mutex> lock(im.mu);
    if (!im.st.error.empty()) throw Error(im.st.error);
    last = im.st.ended;
    if (is_last) *is_last = last;
    salt = std::to_string(im.taken) + (last ? " last" : "");
    auto& g = out[im.plan->nodes[im.source].graph->id];
    g.outputs = im.integrated;
    g.metrics = im.source_ctx->metrics;
    g.salt = salt;
  }
  for (auto& pf : im.per_frame) {
    const auto& pn = im.plan->nodes[pf.node];
    auto& ctx = *pf.snap_ctx;
    {
      std::lock_guard<std::mutex> lock(im.mu);
      ctx.outputs.clear();
    }
    // One before the last stops when the walk is over: the last snapshot does the whole work again.
    ctx.set_end(last ? nullptr : &im.over);
    // Its inputs: the source's value the frames so far came in, or a chained node's upstream snapshot (not the
    // deltas it was fed).
    for (const auto& w : pf.wires)
      ctx.fed[w.port] = w.from == im.source ? out[im.plan->nodes[im.source].graph->id].outputs.at(w.from_port)
                                            : out[im.plan->nodes[w.from].graph->id].outputs.at(w.from_port);
    if (im.taken > 0) {
      try {
        pf.frames->snapshot(ctx, last);
      } catch (const Cancelled&) {
        throw;
      } catch (const std::exception& e) {
        throw Error(error_line(pn, e));
      }
    }
    std::lock_guard<std::mutex> lock(im.mu);
    auto& g = out[pn.graph->id];
    g.outputs = ctx.outputs;
    g.metrics = ctx.metrics;
    g.salt = salt;
  }
  return out;
}

}  // namespace cellmap::engine
