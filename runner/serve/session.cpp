#include "session.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <sstream>
#include <stdexcept>

#include "atomic_write.hpp"

namespace cellmap::serve {

using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

Session::Session(engine::Engine& engine, engine::RunRequest req, SceneOptions opt)
    : engine_(engine), req_(std::move(req)), opt_(opt) {}

// The cell's files by role. Two nodes reading one file is one file; two different files of one role are refused,
// since the editor would rewrite one and leave the other unseen. A single role of the scene declared by several
// nodes is the first by node id, with a warning naming the others.
void Session::find_roles() {
  try {
    roles_ = engine_.roles(req_);
  } catch (const std::exception& e) {
    throw std::runtime_error(e.what());
  }
  const std::pair<Role, std::filesystem::path*> files[] = {
      {Role::EditsFile, &files_.edits}, {Role::ZonesFile, &files_.zones}, {Role::SeedFile, &files_.seed}};
  for (const auto& [role, file] : files)
    for (const auto& b : roles_) {
      if (b.role != role) continue;
      if (file->empty()) *file = b.file;
      else if (*file != b.file)
        throw std::runtime_error(fmt::format("the graph reads two {} files, {} and {} (node '{}'); the editor rewrites "
                                             "one of each role",
                                             role_info(role).name, file->string(), b.file.string(), b.node));
    }
  for (const auto& info : role_table()) {
    if (!info.single || info.target == RoleTarget::Parameter) continue;
    const engine::RoleBinding* used = first(roles_, info.role);
    for (const auto& b : roles_)
      if (b.role == info.role && b.node != used->node)
        spdlog::warn("serve: nodes '{}' and '{}' both have role {}; the editor shows '{}'", used->node, b.node,
                     info.name, used->node);
  }
}

void Session::start() {
  find_roles();
  // The journal of a save in progress lives beside the first of the files; one left behind is a save a crash
  // cut short, undone here before anything reads the files.
  for (const auto* f : {&files_.edits, &files_.zones, &files_.seed})
    if (!f->empty() && journal_.empty()) journal_ = f->parent_path() / ".cellmap-save.journal";
  if (!journal_.empty() && FileSwap::recover(journal_))
    spdlog::warn("{}: a save was cut short; its files are back as they were before it", journal_.string());
  for (const auto* f : {&files_.edits, &files_.zones, &files_.seed, &journal_})
    if (!f->empty()) remove_stale_temps(*f);
  auto r = run_graph();
  if (!r.ok) throw std::runtime_error(r.error);
  std::lock_guard<std::mutex> lock(mu_);
  scene_ = r.scene;
  scene_frames_ = pass_frames_.load();
  last_run_ = r.stats;
  docs_ = read_docs();
  known_texts_ = disk_texts();
}

Session::RunOutcome Session::run_graph() {
  Capture cap;
  engine::RunHooks hooks;
  hooks.cache = &cache_;
  hooks.on_node = [&](const engine::NodeView& v) { cap.add(v); };
  std::ostringstream out, err;
  const auto t0 = Clock::now();
  const int status = runner_ ? runner_(req_, out, err, hooks) : engine_.run(req_, out, err, hooks);
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  RunOutcome r;
  r.ok = status == engine::kExitOk;
  std::string e = err.str();
  while (!e.empty() && e.back() == '\n') e.pop_back();
  if (e.rfind("error: ", 0) == 0) e = e.substr(7);
  r.error = r.ok ? "" : (e.empty() ? "the graph failed" : e);
  int cached = 0;
  for (const auto& [id, n] : cap.nodes) cached += n.cached;
  r.stats = {{"ok", r.ok}, {"error", r.error}, {"ms", ms}, {"nodes", cap.nodes.size()}, {"cached", cached}};
  if (r.ok) {
    std::shared_ptr<const Scene> prev;
    {
      std::lock_guard<std::mutex> lock(mu_);
      prev = scene_;
    }
    const auto t1 = Clock::now();
    r.scene = make_scene(cap, roles_, opt_, prev.get());
    r.stats["scene_ms"] = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  }
  spdlog::info("serve: graph run {} in {:.0f} ms ({} of {} nodes from the cache){}", r.ok ? "done" : "failed", ms,
               cached, cap.nodes.size(), r.ok ? "" : ": " + r.error);
  return r;
}

json Session::read_docs() const {
  json d = json::object();
  auto one = [&](const char* name, const std::filesystem::path& p) {
    if (p.empty()) return;
    json f = {{"file", p.filename().string()}};
    try {
      f["doc"] = yaml_file_to_json(p);
    } catch (const std::exception& e) {
      f["doc"] = nullptr;
      f["error"] = e.what();
    }
    d[name] = f;
  };
  one("edits", files_.edits);
  one("zones", files_.zones);
  one("seed", files_.seed);
  return d;
}

std::string Session::disk_texts() const {
  std::string s;
  for (const auto* p : {&files_.edits, &files_.zones, &files_.seed})
    if (!p->empty()) s += read_text(*p).value_or("<missing>") + '\0';
  return s;
}

std::shared_ptr<const Scene> Session::scene() const {
  std::lock_guard<std::mutex> lock(mu_);
  return scene_;
}

std::uint64_t Session::revision() const {
  std::lock_guard<std::mutex> lock(mu_);
  return revision_;
}

json Session::state() const {
  std::lock_guard<std::mutex> lock(mu_);
  json s = scene_ ? scene_->meta : json::object();
  s["revision"] = revision_;
  s["files"] = docs_;
  s["run"] = last_run_;
  if (live_status_) s["live"] = live_status_();
  return s;
}

Session::Reply Session::save(const json& body) {
  std::lock_guard<std::mutex> save_lock(save_mu_);
  if (!body.is_object() || !body.contains("revision") || !body["revision"].is_number_unsigned())
    return {400, {{"error", "the body needs a revision"}}};
  for (const auto& [key, _] : body.items())
    if (key != "revision" && key != "edits" && key != "zones" && key != "seed")
      return {400, {{"error", "unknown key '" + key + "' (a save holds revision, edits, zones, seed)"}}};
  {
    std::lock_guard<std::mutex> lock(mu_);
    // A file changed by someone else since this session last saw it is a new revision too.
    if (disk_texts() != known_texts_) {
      ++revision_;
      docs_ = read_docs();
      known_texts_ = disk_texts();
      changed_.notify_all();
    }
    if (body["revision"].get<std::uint64_t>() != revision_)
      return {409, {{"error", "the cell changed since this page loaded it (revision " +
                                   std::to_string(body["revision"].get<std::uint64_t>()) + ", now " +
                                   std::to_string(revision_) + "); reload and redo the change"},
                    {"revision", revision_}}};
  }
  const auto t0 = Clock::now();
  FileSwap swap(journal_);
  try {
    using Writer = std::string (*)(const json&, const std::optional<std::string>&);
    auto stage = [&](const char* key, const std::filesystem::path& file, Writer text) {
      if (!body.contains(key) || body[key].is_null()) return;
      if (file.empty()) throw std::invalid_argument(std::string("the graph reads no ") + key + " file");
      const auto old = read_text(file);
      std::string t = text(body[key], old);  // the file's comments and layout kept, only what changed rewritten
      if (old != t) swap.add(file, std::move(t));
    };
    stage("edits", files_.edits, edits_yaml);
    stage("zones", files_.zones, zones_yaml);
    stage("seed", files_.seed, seed_yaml);
  } catch (const std::exception& e) {
    return {400, {{"error", e.what()}}};
  }
  try {
    swap.commit();
  } catch (const std::exception& e) {
    try {
      swap.undo();
    } catch (const std::exception&) {
      // The journal stays: the next start puts the files back.
    }
    return {500, {{"error", e.what()}}};
  }
  const double files_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  auto r = run_graph();
  r.stats["files_ms"] = files_ms;  // the journal and the files written, before the run
  if (!r.ok) {
    swap.undo();
    return {422, {{"error", r.error}, {"run", r.stats}}};
  }
  swap.finish();
  {
    std::lock_guard<std::mutex> lock(mu_);
    scene_ = r.scene;
    scene_frames_ = pass_frames_.load();
    last_run_ = r.stats;
    docs_ = read_docs();
    known_texts_ = disk_texts();
    ++revision_;
    changed_.notify_all();
  }
  json st = state();
  st["run"]["save_ms"] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();  // all of it
  return {200, st};
}

bool Session::rerun() {
  std::lock_guard<std::mutex> save(save_mu_);
  auto r = run_graph();
  std::lock_guard<std::mutex> lock(mu_);
  if (r.ok) {
    scene_ = r.scene;
    scene_frames_ = pass_frames_.load();
    // The frames that came during the pass stay marked over its workspace.
    marks_.reset(scene_->basis, scene_frames_);
    marks_basis_ = scene_.get();
    publish_marks_locked();
  }
  last_run_ = r.stats;
  ++revision_;
  changed_.notify_all();
  return r.ok;
}

void Session::mark_frame(const PointCloud& points, std::size_t frame) {
  std::lock_guard<std::mutex> lock(mu_);
  if (!scene_) return;
  if (marks_basis_ != scene_.get()) {  // a save's pass made this scene
    marks_.reset(scene_->basis, scene_frames_);
    marks_basis_ = scene_.get();
  }
  if (!marks_.add(points, frame)) return;
  publish_marks_locked();
  ++revision_;
  changed_.notify_all();
}

// A copy of the scene with the marks' buffer: the pass's buffers are shared, not copied.
void Session::publish_marks_locked() {
  if (!scene_ || !marks_.ready()) return;
  auto sc = std::make_shared<Scene>(*scene_);
  auto b = marks_.buffer();
  b->version = next_buffer_version();
  sc->buffers["marks"] = b;
  sc->meta["buffers"]["marks"] = buffer_json("marks", *b);
  sc->meta["marks_frames"] = scene_frames_;
  scene_ = sc;
  marks_basis_ = sc.get();
}

bool Session::wait_change(std::uint64_t seen, std::chrono::milliseconds timeout) {
  std::unique_lock<std::mutex> lock(mu_);
  return changed_.wait_for(lock, timeout, [&] { return stopped_ || revision_ > seen; }) && !stopped_;
}

void Session::stop() {
  std::lock_guard<std::mutex> lock(mu_);
  stopped_ = true;
  changed_.notify_all();
}

}  // namespace cellmap::serve
