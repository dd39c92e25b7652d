#pragma once
// A live run (docs/live.md): the graph's live source runs for the whole walk, the per-frame nodes it feeds
// integrate each frame as it comes, and a caller runs the rest of the graph on a schedule, on snapshots of those
// nodes (Engine::run with RunHooks::given). `cellmap live` is one such caller.
#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/engine/engine.hpp"

namespace cellmap::engine {

// The graph's own diagnostics, as LiveRun's constructor throws them: each line already reads
// "FILE:LINE:COL: error: ...", so a caller prints them as they are (its other refusals are one clause).
class GraphInvalid : public Error {
 public:
  using Error::Error;
};

struct LiveStatus {
  std::string source;                  // the live source's node id
  std::vector<std::string> per_frame;  // the per-frame nodes it feeds
  std::size_t emitted = 0;     // values the source emitted so far (for a depth source: frames)
  std::size_t integrated = 0;  // of those, integrated by the per-frame nodes
  std::size_t rounds = 0;      // add() rounds: fewer than `integrated` when frames came faster than they were taken
                               // (each round then takes every frame that came meanwhile: none is lost)
  bool source_done = false;    // the source's run() returned (or failed)
  bool ended = false;          // and its final value is integrated: the next snapshot is the last
  bool end_asked = false;      // end_walk() was called
  std::string error;           // the source or a per-frame node failed: one line; the run cannot go on
  double last_add_ms = 0;      // the latest add() round, every per-frame node
  double max_add_ms = 0;
  double median_add_ms = 0, p95_add_ms = 0;
};

class LiveRun {
 public:
  // Plans the graph once (the live nodes keep their state across passes). Throws Error with the graph's
  // diagnostics, or when it has no live source, more than one, or a live source with wired inputs. `source_sets`
  // are parameters for the source (cellmap live's --hl2ss), applied only once the graph is known to have one, so
  // a graph without a source is refused for that and not for a parameter it lacks; a graph whose source is
  // another (a recording replayed) is refused for the parameter it lacks, naming its source.
  LiveRun(Engine& engine, const RunRequest& req, const std::vector<std::pair<std::string, std::string>>& source_sets = {});
  ~LiveRun();  // stops the source (it sees Context::cancelled) and joins its threads
  LiveRun(const LiveRun&) = delete;
  LiveRun& operator=(const LiveRun&) = delete;

  // Called on the per-frame thread after each round with what the last per-frame nodes of the chain emitted in
  // add() (their delta: e.g. the frame's new points), by node id, and the frames integrated with this round.
  // Set it before start().
  void on_delta(std::function<void(const std::string& node, const std::map<std::string, DataPtr>& delta, std::size_t frames)> f);
  void start();
  // Ends the walk: the source sees Context::cancelled and returns with what it has, the per-frame nodes take that
  // in, and the next snapshot is the last. The person's "done" (cellmap live's first Ctrl-C, the page's button).
  void end_walk();
  // Turns true once the walk is over, by end_walk() or the source's return (not its failure): a pass on an
  // earlier snapshot is then superseded by the last one, so a caller gives it as RunHooks::abandon.
  const std::atomic<bool>& walk_over() const;
  LiveStatus status() const;
  // Blocks until more than `integrated` frames are integrated, the walk ended or `timeout` passed.
  void wait(std::size_t integrated, std::chrono::milliseconds timeout) const;
  // The source's value and every per-frame node's outputs as of the frames integrated so far, for
  // RunHooks::given; after the walk ended, the last snapshot (FrameNode::snapshot with last = true), which `last`
  // says. Throws Error when a per-frame node's snapshot fails, naming the node, and Cancelled when one before the
  // last was cut short because the walk is over (a refit of the whole walk that the last snapshot redoes).
  std::map<std::string, GivenNode> snapshot(bool* last = nullptr);
  // When the source emitted values [from, to) (steady clock): a caller's frame-to-map latency.
  std::vector<std::chrono::steady_clock::time_point> arrivals(std::size_t from, std::size_t to) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cellmap::engine
