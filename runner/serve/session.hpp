#pragma once
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>

#include "cell_files.hpp"
#include "cellmap/engine/engine.hpp"
#include "cellmap/engine/node_cache.hpp"
#include "live_marks.hpp"
#include "scene.hpp"

namespace cellmap::serve {

// One served cell: the graph, the files it reads that the editor may write, the node cache, and the latest
// run's scene. Saves are serialised; each is checked against the revision the page started from.
class Session {
 public:
  Session(engine::Engine& engine, engine::RunRequest req, SceneOptions opt);

  // How the graph runs (default: Engine::run of the request): `cellmap live` runs a pass on its live snapshot.
  using Runner = std::function<int(const engine::RunRequest& req, std::ostream& out, std::ostream& err,
                                   engine::RunHooks& hooks)>;
  void set_runner(Runner r) { runner_ = std::move(r); }
  // An object the state carries as "live" (cellmap live's walk: frames, passes, calibration), read per request.
  void set_live_status(std::function<nlohmann::ordered_json()> f) { live_status_ = std::move(f); }
  // What the page's "end the walk" asks for (POST /api/live/end); none outside cellmap live.
  void set_live_end(std::function<void()> f) { live_end_ = std::move(f); }
  bool end_walk() const {
    if (live_end_) live_end_();
    return static_cast<bool>(live_end_);
  }

  // Finds the cell's files and runs the graph once. Throws std::runtime_error if the graph is invalid or fails.
  void start();

  std::shared_ptr<const Scene> scene() const;
  nlohmann::ordered_json state() const;  // the scene's metadata, the files' contents, the revision and the last run
  std::uint64_t revision() const;

  struct Reply {
    int status;  // HTTP status
    nlohmann::ordered_json body;
  };
  // body: {revision, edits?, zones?, seed?}. 200 with the new state; 409 if the revision is not the current
  // one (the files are left alone); 400 for a malformed body; 422 if the graph refused the files (they are put
  // back as they were).
  Reply save(const nlohmann::ordered_json& body);
  // Runs the graph on the files as they are (a live pass), between saves; the revision moves on either way, so
  // the page reloads, and a failed run keeps the previous scene with the run's error. Returns whether it ran ok.
  bool rerun();
  // cellmap live: a frame's points (map frame) marked into the shown workspace until a pass holds them
  // (live_marks.hpp); `frame` counts the walk's frames so far. And how many frames the pass running now holds.
  void mark_frame(const PointCloud& points, std::size_t frame);
  void pass_frames(std::size_t frames) { pass_frames_ = frames; }

  // Blocks until the revision passes `seen` or the timeout ends; false on timeout or stop().
  bool wait_change(std::uint64_t seen, std::chrono::milliseconds timeout);
  void stop();

  const CellFiles& files() const { return files_; }

 private:
  struct RunOutcome {
    bool ok;
    std::string error;
    nlohmann::ordered_json stats;
    std::shared_ptr<Scene> scene;
  };
  void find_roles();
  RunOutcome run_graph();
  nlohmann::ordered_json read_docs() const;
  std::string disk_texts() const;

  engine::Engine& engine_;
  engine::RunRequest req_;
  SceneOptions opt_;
  std::vector<engine::RoleBinding> roles_;  // what the graph's nodes are to the editor (cellmap/roles.hpp)
  CellFiles files_;
  std::filesystem::path journal_;  // of the save in progress (FileSwap)
  engine::NodeCache cache_;
  Runner runner_;
  std::function<nlohmann::ordered_json()> live_status_;
  std::function<void()> live_end_;
  LiveMarks marks_;                 // under mu_
  const Scene* marks_basis_ = nullptr;  // the scene marks_ was reset on
  std::atomic<std::size_t> pass_frames_{0};
  std::size_t scene_frames_ = 0;    // what the shown scene's pass held
  void publish_marks_locked();

  std::mutex save_mu_;  // one save (and run) at a time
  mutable std::mutex mu_;
  std::condition_variable changed_;
  bool stopped_ = false;
  std::uint64_t revision_ = 1;
  std::shared_ptr<const Scene> scene_;
  nlohmann::ordered_json docs_;      // the files as the page edits them
  std::string known_texts_;  // the files' text as this session last read or wrote them
  nlohmann::ordered_json last_run_;
};

}  // namespace cellmap::serve
