#include "staging.hpp"

#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>

#include "cellmap/error.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {

bool process_gone(long pid) { return pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// The pid in ".<name>.cellmap-<pid>-<n>.tmp" or ".<name>.cellmap-old-<pid>", or 0 when `entry` is not one.
long staged_pid(const std::string& entry, const std::string& name, bool& old) {
  const std::string head = "." + name + ".cellmap-";
  if (entry.compare(0, head.size(), head) != 0) return 0;
  std::string rest = entry.substr(head.size());
  old = rest.compare(0, 4, "old-") == 0;
  if (old) rest.erase(0, 4);
  char* end = nullptr;
  const long pid = std::strtol(rest.c_str(), &end, 10);
  if (end == rest.c_str()) return 0;
  if (old ? *end != '\0' : (*end != '-' || rest.size() < 4 || rest.compare(rest.size() - 4, 4, ".tmp") != 0)) return 0;
  return pid;
}

// A run killed (SIGKILL, power) leaves its staged files beside the outputs; the next run that writes the same
// output removes them, and puts back an old folder output the dead run had moved aside but not yet replaced.
void sweep_dead(const fs::path& final_path) {
  std::error_code ec;
  const std::string name = final_path.filename().string();
  for (const auto& e : fs::directory_iterator(final_path.parent_path(), ec)) {
    bool old = false;
    const long pid = staged_pid(e.path().filename().string(), name, old);
    if (!process_gone(pid)) continue;
    std::error_code rc;
    if (old && !fs::exists(final_path, rc)) fs::rename(e.path(), final_path, rc);
    else fs::remove_all(e.path(), rc);
  }
}

}  // namespace

Staging::~Staging() {
  if (!done_) discard();
}

fs::path Staging::stage(const fs::path& final_path) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [tmp, fin] : files_)
    if (fin == final_path) throw Error(fmt::format("two outputs of this run write the same file {}", final_path.string()));
  std::error_code ec;
  fs::create_directories(final_path.parent_path(), ec);
  if (ec) throw Error(fmt::format("cannot create folder {}: {}", final_path.parent_path().string(), ec.message()));
  sweep_dead(final_path);
  const fs::path tmp = final_path.parent_path() /
                       fmt::format(".{}.cellmap-{}-{}.tmp", final_path.filename().string(), getpid(), files_.size());
  files_.emplace_back(tmp, final_path);
  return tmp;
}

std::vector<fs::path> Staging::commit() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<fs::path> out;
  for (const auto& [tmp, fin] : files_) {
    std::error_code ec;
    if (!fs::exists(tmp, ec)) throw Error(fmt::format("{}: the node that staged it wrote nothing", fin.string()));
  }
  for (const auto& [tmp, fin] : files_) {
    std::error_code ec;
    // A folder output (a recording) replaces the old folder whole: rename() cannot overwrite a non-empty one.
    fs::path old;
    if (fs::is_directory(fin, ec) && !fs::is_empty(fin, ec)) {
      old = fin.parent_path() / ("." + fin.filename().string() + ".cellmap-old-" + std::to_string(getpid()));
      fs::rename(fin, old, ec);
      if (ec) throw Error(fmt::format("cannot move the old {} aside: {}", fin.string(), ec.message()));
    }
    fs::rename(tmp, fin, ec);
    if (!old.empty()) fs::remove_all(old, ec);
    if (ec) throw Error(fmt::format("cannot move {} into place: {}", fin.string(), ec.message()));
    out.push_back(fin);
  }
  done_ = true;
  return out;
}

std::vector<fs::path> Staging::finals() {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<fs::path> out;
  for (const auto& [tmp, fin] : files_) out.push_back(fin);
  return out;
}

void Staging::discard() {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [tmp, fin] : files_) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  }
  done_ = true;
}

}  // namespace cellmap::engine
