#include "live.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <malloc.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <optional>
#include <variant>
#include <atomic>
#include <csignal>
#include <iostream>
#include <mutex>
#include <sstream>
#include <thread>

#include "cellmap/engine/live.hpp"
#include "cellmap/engine/node_cache.hpp"
#include "serve/atomic_write.hpp"
#include "cellmap/types/cloud.hpp"
#include "serve/session.hpp"

namespace fs = std::filesystem;

namespace cellmap::runner {

using Clock = std::chrono::steady_clock;
using json = nlohmann::ordered_json;

void add_live_options(CLI::App& cmd, LiveArgs& a) {
  cmd.add_option("--hl2ss", a.hl2ss,
                 "The headset's hl2ss server, HOST[:PORT] (sets the graph's host and port, as graphs/cell_live.yaml "
                 "takes them). Without it the graph's own live source runs: a recording replayed at its pace "
                 "(graphs/cell_live_replay.yaml with --set recording=FOLDER)");
  cmd.add_option("--period", a.period, "Seconds from one pass of the scheduled nodes to the next (one that takes longer is followed at once)")
      ->check(CLI::Range(0.05, 600.0))->capture_default_str();
  cmd.add_flag("--no-serve", a.no_serve, "No page: map until the walk ends, write the last pass and exit");
  serve::add_serve_options(cmd, a.serve);
}

namespace {

// The first Ctrl-C ends the walk (its last pass still runs); once the walk has ended, or at the next one, the
// run stops, as elsewhere. SIGTERM (a service manager, a test's teardown) stops it at once.
std::atomic<int> g_interrupts{0};
std::atomic<bool> g_walk_over{false};
std::atomic<std::int64_t> g_interrupt_ns{0};  // CLOCK_MONOTONIC at the first Ctrl-C: when the person ended the walk
std::int64_t monotonic_ns() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);  // async-signal-safe
  return static_cast<std::int64_t>(t.tv_sec) * 1000000000 + t.tv_nsec;
}
void on_interrupt(int) {
  if (g_interrupts.fetch_add(1) == 0 && !g_walk_over.load()) {
    g_interrupt_ns = monotonic_ns();
    const char msg[] = "\ninterrupt: ending the walk; its last pass runs now (press again to stop)\n";
    (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
    return;
  }
  if (engine::request_cancel()) _exit(engine::kExitInterrupted);
  const char msg[] = "\ninterrupt: stopping after the running nodes; press again to abort\n";
  (void)!write(STDERR_FILENO, msg, sizeof msg - 1);
}
void on_terminate(int) {
  if (engine::request_cancel()) _exit(engine::kExitInterrupted);
}

// HOST[:PORT] as the graph's parameters; an IPv6 address goes in brackets ([::1]:3805). None without --hl2ss: the
// graph's source is then its own (a recording replayed).
std::vector<std::pair<std::string, std::string>> endpoint_sets(const std::string& at) {
  std::vector<std::pair<std::string, std::string>> sets;
  if (at.empty()) return sets;
  std::string host = at, port;
  if (!at.empty() && at.front() == '[') {
    const auto close = at.find(']');
    if (close == std::string::npos) throw CLI::ValidationError("--hl2ss", at + ": an IPv6 address needs its closing ]");
    host = at.substr(1, close - 1);
    if (close + 1 < at.size()) {
      if (at[close + 1] != ':') throw CLI::ValidationError("--hl2ss", at + ": expected :PORT after ]");
      port = at.substr(close + 2);
    }
  } else if (const auto colon = at.rfind(':'); colon != std::string::npos && at.find(':') == colon) {
    host = at.substr(0, colon);
    port = at.substr(colon + 1);
  }
  if (host.empty()) throw CLI::ValidationError("--hl2ss", "'" + at + "': no host");
  if (!port.empty() && (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 ||
                        std::stoi(port) < 1 || std::stoi(port) > 65535))
    throw CLI::ValidationError("--hl2ss", "'" + at + "': the port must be a number from 1 to 65535");
  sets.emplace_back("host", host);
  if (!port.empty()) sets.emplace_back("port", port);
  return sets;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

// The passes of one walk and what each cost, for the page and live-report.json.
class Passes {
 public:
  // `calibration`: the node and metric with the RangeCalibration role (cellmap/roles.hpp), if the graph has one.
  Passes(engine::LiveRun& live, std::optional<std::pair<std::string, std::string>> calibration)
      : live_(live), calibration_(std::move(calibration)) {}

  // One pass of the scheduled nodes on the live snapshot; the frames it newly holds get their latency when it
  // ends.
  int run(engine::Engine& engine, const engine::RunRequest& req, std::ostream& out, std::ostream& err,
          engine::RunHooks& hooks, const std::function<void(std::size_t)>& on_frames = {}) {
    const auto t0 = Clock::now();
    latest_abandoned_ = false;
    std::map<std::string, engine::GivenNode> given;
    std::size_t frames = 0;
    bool last = false;
    try {
      frames = live_.status().integrated;
      given = live_.snapshot(&last);
      if (on_frames) on_frames(frames);
      note_calibration(given);
    } catch (const Cancelled&) {
      if (engine::cancel_requested()) {
        err << "error: interrupted\n";
        return engine::kExitInterrupted;
      }
      abandoned(frames, t0, err);
      return engine::kExitInterrupted;
    } catch (const std::exception& e) {  // a snapshot's failure is this pass's, not the walk's
      err << "error: " << e.what() << "\n";
      return engine::kExitFailed;
    }
    hooks.given = &given;
    // A pass before the last is superseded once the walk is over: it stops and writes nothing.
    hooks.abandon = last ? nullptr : &live_.walk_over();
    std::ostringstream errors;
    const int rc = engine.run(req, out, errors, hooks);
    if (rc == engine::kExitInterrupted && !last && !engine::cancel_requested()) {
      abandoned(frames, t0, err);
      return rc;
    }
    err << errors.str();
    const auto t1 = Clock::now();
    // A pass frees its intermediates, and a refit the fuser's batch buffers, but glibc keeps freed heap for the
    // next allocation: without this the walk's RSS stepped up at each refit and stayed there (docs/live.md).
    malloc_trim(0);
    std::lock_guard<std::mutex> lock(mu_);
    json p = {{"frames", frames}, {"ok", rc == engine::kExitOk},
              {"ms", std::chrono::duration<double, std::milli>(t1 - t0).count()}};
    if (rc == engine::kExitOk && last && end_asked_ && !end_to_final_ms_)
      end_to_final_ms_ = std::chrono::duration<double, std::milli>(t1 - *end_asked_).count();
    if (rc == engine::kExitOk) {
      for (const auto& t : live_.arrivals(shown_, frames))
        latency_ms_.push_back(std::chrono::duration<double, std::milli>(t1 - t).count());
      shown_ = std::max(shown_, frames);
    } else {
      std::string e = errors.str();
      if (auto nl = e.find('\n'); nl != std::string::npos) e = e.substr(0, nl);
      p["error"] = e.rfind("error: ", 0) == 0 ? e.substr(7) : e;
    }
    passes_.push_back(p);
    return rc;
  }

  // The person ends the walk (`asked`: when the Ctrl-C or the page's request came).
  void end_walk(Clock::time_point asked) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (!end_asked_) end_asked_ = asked;
    }
    live_.end_walk();
  }

  json status(double period) const {
    const engine::LiveStatus st = live_.status();
    std::lock_guard<std::mutex> lock(mu_);
    // A pass the walk's end abandoned ran neither well nor badly: counted apart.
    std::size_t ok = 0, abandoned = 0;
    for (const auto& p : passes_) {
      ok += p["ok"].get<bool>();
      abandoned += p.value("abandoned", false);
    }
    json j = {{"source", st.source},    {"frames", st.emitted},        {"integrated", st.integrated},
              {"rounds", st.rounds},    {"passes", passes_.size() - abandoned}, {"passes_ok", ok},
              {"passes_abandoned", abandoned},
              {"shown", shown_},        {"ended", st.ended},  {"end_asked", st.end_asked},            {"period_s", period},
              {"add_ms_median", st.median_add_ms}, {"add_ms_p95", st.p95_add_ms}, {"add_ms_max", st.max_add_ms},
              {"latency_ms_median", percentile(latency_ms_, 0.5)}, {"latency_ms_p95", percentile(latency_ms_, 0.95)},
              {"marked", marked_}, {"mark_ms_median", percentile(mark_ms_, 0.5)}, {"mark_ms_p95", percentile(mark_ms_, 0.95)},
              {"marked_arrival_unix_ms", marked_arrival_ms_}};
    if (!range_calibration_.empty()) j["range_calibration"] = range_calibration_;
    if (end_to_final_ms_) j["end_to_final_ms"] = *end_to_final_ms_;
    if (!passes_.empty()) j["last_pass"] = passes_.back();
    if (!st.error.empty()) j["error"] = st.error;
    return j;
  }
  // The frames up to `frames` are on the page, marked: their frame-to-screen-data latency.
  void marked(std::size_t frames) {
    const auto now = Clock::now();
    std::lock_guard<std::mutex> lock(mu_);
    const auto arrived = live_.arrivals(marked_, frames);
    for (const auto& t : arrived) mark_ms_.push_back(std::chrono::duration<double, std::milli>(now - t).count());
    marked_ = std::max(marked_, frames);
    // The newest marked frame's arrival on the wall clock, which a page on this machine shares: its frame to
    // screen is the time it drew the marks less this.
    if (!arrived.empty())
      marked_arrival_ms_ = std::chrono::duration<double, std::milli>(
                               (std::chrono::system_clock::now() - (now - arrived.back())).time_since_epoch())
                               .count();
  }
  void note_calibration(const std::map<std::string, engine::GivenNode>& given) {
    if (!calibration_) return;
    auto g = given.find(calibration_->first);
    if (g == given.end()) return;
    for (const auto& [name, v] : g->second.metrics)
      if (name == calibration_->second && std::holds_alternative<std::string>(v)) {
        std::lock_guard<std::mutex> lock(mu_);
        range_calibration_ = std::get<std::string>(v);
      }
  }
  std::size_t count() const {
    std::lock_guard<std::mutex> lock(mu_);
    return passes_.size();
  }
  // The latest run() was abandoned (and not failed).
  bool last_abandoned() const { return latest_abandoned_.load(); }
  json report(double period) const {
    json j = status(period);
    std::lock_guard<std::mutex> lock(mu_);
    j["pass_list"] = passes_;
    j["latency_ms"] = latency_ms_;
    j["mark_ms"] = mark_ms_;
    return j;
  }

 private:
  // A pass the walk's end cut short: recorded, not counted as failed.
  void abandoned(std::size_t frames, Clock::time_point t0, std::ostream& err) {
    err << "error: abandoned: the walk is over and its last pass follows\n";
    latest_abandoned_ = true;
    std::lock_guard<std::mutex> lock(mu_);
    passes_.push_back({{"frames", frames}, {"ok", false}, {"abandoned", true},
                       {"ms", std::chrono::duration<double, std::milli>(Clock::now() - t0).count()}});
  }

  engine::LiveRun& live_;
  mutable std::mutex mu_;
  std::vector<json> passes_;
  std::vector<double> latency_ms_;
  std::size_t shown_ = 0;  // frames the last good pass held
  std::vector<double> mark_ms_;
  std::size_t marked_ = 0;
  double marked_arrival_ms_ = 0;  // Unix time
  std::optional<std::pair<std::string, std::string>> calibration_;
  std::string range_calibration_;
  std::optional<Clock::time_point> end_asked_;  // the person's end of the walk
  std::optional<double> end_to_final_ms_;       // from it to the last pass's files in place
  std::atomic<bool> latest_abandoned_{false};
};

// The first Ctrl-C ends the walk at once, also while a pass runs (which then stops: the last one supersedes it).
// The signal handler cannot take the live run's locks, so this thread looks every 10 ms.
class InterruptWatch {
 public:
  explicit InterruptWatch(Passes& passes)
      : thread_([this, &passes] {
          while (!done_.load()) {
            if (const std::int64_t at = g_interrupt_ns.load(); at != 0) {
              const auto age = std::chrono::nanoseconds(monotonic_ns() - at);
              passes.end_walk(Clock::now() - std::chrono::duration_cast<Clock::duration>(age));
              return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
          }
        }) {}
  ~InterruptWatch() {
    done_ = true;
    thread_.join();
  }
  InterruptWatch(const InterruptWatch&) = delete;
  InterruptWatch& operator=(const InterruptWatch&) = delete;

 private:
  std::atomic<bool> done_{false};
  std::thread thread_;
};

// The range calibration the fuser reports, for the page: the per-frame nodes' "live_calibration" metric.
void write_report(const fs::path& out, const json& report) {
  fs::create_directories(out);
  serve::write_atomically(out / "live-report.json", report.dump(2) + "\n");
}

// Waits until the schedule fires: a period since the last pass started, with new frames in, or the walk's end.
// false when the run stops (the walk ended and its last pass is to run, or an error, or an interrupt). Once the
// walk is over no pass starts before the last: it would be superseded.
bool next_pass(engine::LiveRun& live, std::size_t passed, Clock::time_point last, double period) {
  const auto due = last + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period));
  for (;;) {
    if (engine::cancel_requested()) return false;
    const auto st = live.status();
    if (st.ended || !st.error.empty()) {
      g_walk_over = true;  // a Ctrl-C from now on stops the run: there is no walk left to end
      return false;
    }
    if (live.walk_over().load()) {
      live.wait(st.integrated, std::chrono::milliseconds(50));
      continue;
    }
    if (st.integrated > passed && Clock::now() >= due) return true;
    live.wait(st.integrated, std::chrono::milliseconds(50));
    if (Clock::now() < due) std::this_thread::sleep_for(std::min<Clock::duration>(std::chrono::milliseconds(50), due - Clock::now()));
  }
}

int finish(engine::LiveRun& live, const Passes& passes, const fs::path& out, double period, bool last_ok) {
  const auto st = live.status();
  // A walk that never got to a pass wrote nothing but its recording: no report to leave beside it.
  if (passes.count() > 0) write_report(out, passes.report(period));
  if (!st.error.empty()) {
    std::cerr << "error: " << st.error << "\n";
    return st.error == "interrupted" ? engine::kExitInterrupted : engine::kExitFailed;
  }
  if (engine::cancel_requested()) return engine::kExitInterrupted;
  return last_ok ? engine::kExitOk : engine::kExitFailed;
}

}  // namespace

int live(engine::Engine& engine, engine::RunRequest req, const LiveArgs& a) {
  const fs::path out = engine::output_folder(req);
  std::unique_ptr<engine::LiveRun> made;
  try {
    made = std::make_unique<engine::LiveRun>(engine, req, endpoint_sets(a.hl2ss));
  } catch (const engine::GraphInvalid& e) {
    std::cerr << e.what() << "\n";
    return engine::kExitInvalid;
  } catch (const Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return engine::kExitInvalid;
  }
  engine::LiveRun& live = *made;
  // The per-frame node that says which range bias it fuses with, for the page's live line.
  std::optional<std::pair<std::string, std::string>> calibration;
  for (const auto& b : engine.roles(req))
    if (b.role == Role::RangeCalibration && !calibration) calibration.emplace(b.node, b.name);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_terminate);
  // The passes plan the graph as the live run did: with the source's parameters, the user's --set last.
  {
    auto sets = endpoint_sets(a.hl2ss);
    sets.insert(sets.end(), req.sets.begin(), req.sets.end());
    req.sets = sets;
  }
  Passes passes(live, calibration);
  InterruptWatch interrupts(passes);
  const auto follow = [&] {
    live.start();
    spdlog::info("live: following '{}'{} (a pass every {:.2f} s)", live.status().source,
                 a.hl2ss.empty() ? std::string() : " at " + a.hl2ss, a.period);
  };

  if (a.no_serve) {
    follow();
    engine::NodeCache cache;
    std::size_t passed = 0;
    auto last = Clock::now();
    auto pass = [&](bool final_pass) {
      engine::RunHooks hooks;
      hooks.cache = &cache;
      std::ostringstream table, err;
      const std::size_t frames = live.status().integrated;
      last = Clock::now();  // the period counts from a pass's start: a pass longer than it is followed at once
      const int rc = passes.run(engine, req, table, err, hooks);
      if (rc == engine::kExitOk) {
        spdlog::info("live: pass on {} frames done", frames);
      } else if (rc == engine::kExitInterrupted && !final_pass && !engine::cancel_requested()) {
        spdlog::info("live: pass on {} frames abandoned: the walk is over and its last pass follows", frames);
      } else {
        const std::string why = passes.status(a.period)["last_pass"].value("error", std::string());
        if (final_pass) spdlog::error("live: the last pass, on {} frames, failed: {}", frames, why);
        else spdlog::warn("live: pass on {} frames failed: {}", frames, why);
      }
      if (final_pass) std::cout << table.str();
      passed = frames;
      return rc == engine::kExitOk;
    };
    while (next_pass(live, passed, last, a.period)) pass(false);
    const bool ok = live.status().ended && live.status().error.empty() && !engine::cancel_requested() && pass(true);
    return finish(live, passes, out, a.period, ok);
  }

  serve::SceneOptions scene;
  scene.max_map_points = a.serve.max_map_points;
  scene.max_robot_triangles = a.serve.max_robot_triangles;
  serve::Session session(engine, req, scene);
  session.set_runner([&](const engine::RunRequest& r, std::ostream& o, std::ostream& e, engine::RunHooks& hooks) {
    return passes.run(engine, r, o, e, hooks, [&](std::size_t frames) { session.pass_frames(frames); });
  });
  // Each round's new points, as the per-frame chain's last nodes emit them, marked into the shown workspace.
  live.on_delta([&](const std::string&, const std::map<std::string, DataPtr>& delta, std::size_t frames) {
    for (const auto& [port, v] : delta)
      if (v && v->type_name() == PointCloud::kType) {
        session.mark_frame(*std::static_pointer_cast<const PointCloud>(v), frames);
        passes.marked(frames);
      }
  });
  follow();
  session.set_live_status([&] { return passes.status(a.period); });
  session.set_live_end([&] { passes.end_walk(Clock::now()); });
  // The page needs a first scene: passes until one holds enough of the walk to run (the robot found).
  std::size_t passed = 0;
  auto last = Clock::now();
  for (;;) {
    if (!next_pass(live, passed, last, a.period) && (!live.status().ended || !live.status().error.empty() ||
                                                      engine::cancel_requested()))
      return finish(live, passes, out, a.period, false);
    passed = live.status().integrated;
    last = Clock::now();
    try {
      session.start();
      break;
    } catch (const std::exception& e) {
      if (passes.last_abandoned()) continue;  // the walk is over: the next try is on its last snapshot
      if (live.status().ended) {
        std::cerr << "error: " << e.what() << "\n";
        return finish(live, passes, out, a.period, false);
      }
      spdlog::warn("live: no workspace yet from {} frames: {}", passed, e.what());
    }
  }
  bool last_ok = true;
  std::thread scheduler([&] {
    while (next_pass(live, passed, last, a.period)) {
      passed = live.status().integrated;
      last = Clock::now();
      session.rerun();
    }
    const auto st = live.status();
    if (st.ended && st.error.empty() && !engine::cancel_requested()) {
      last_ok = session.rerun();
      write_report(out, passes.report(a.period));
      spdlog::info("live: the walk ended after {} frames; the last pass {} (outputs in {}). Ctrl-C ends the page.",
                   st.integrated, last_ok ? "is done" : "failed", out.string());
    } else if (!st.error.empty()) {
      spdlog::error("live: {}", st.error);
    }
  });
  const int rc = serve::serve_session(session, a.serve, "cellmap live");
  scheduler.join();
  const int end = finish(live, passes, out, a.period, last_ok);
  return rc != engine::kExitOk ? rc : end;
}

}  // namespace cellmap::runner
