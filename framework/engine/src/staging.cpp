#include "staging.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cellmap/error.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {

constexpr const char* kJournalHead = "cellmap-commit 1";

bool process_gone(long pid) { return pid > 0 && pid != getpid() && kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

enum class Kind { none, temp, old_folder, backup, journal };

// What a file named by a run's staging is, and the pid that named it: ".<name>.cellmap-<pid>-<n>.tmp",
// ".<name>.cellmap-old-<pid>", ".<name>.cellmap-bak-<pid>", ".cellmap-commit-<pid>.journal[.tmp]".
Kind staged_kind(const std::string& entry, long& pid) {
  pid = 0;
  auto number = [&](const std::string& s, std::size_t& end) {
    char* e = nullptr;
    pid = std::strtol(s.c_str(), &e, 10);
    end = static_cast<std::size_t>(e - s.c_str());
    return end > 0 && pid > 0;
  };
  std::size_t end = 0;
  const std::string commit = ".cellmap-commit-";
  if (entry.compare(0, commit.size(), commit) == 0) {
    const std::string rest = entry.substr(commit.size());
    if (!number(rest, end)) return Kind::none;
    const std::string tail = rest.substr(end);
    return tail == ".journal" || tail == ".journal.tmp" ? Kind::journal : Kind::none;
  }
  const auto at = entry.rfind(".cellmap-");
  if (entry.empty() || entry[0] != '.' || at == std::string::npos || at == 0) return Kind::none;
  std::string rest = entry.substr(at + 9);
  for (const auto& [prefix, kind] : {std::pair{"old-", Kind::old_folder}, std::pair{"bak-", Kind::backup}})
    if (rest.compare(0, 4, prefix) == 0) return number(rest.substr(4), end) && rest.size() == 4 + end ? kind : Kind::none;
  if (!number(rest, end) || rest.size() < end + 5 || rest[end] != '-' || rest.compare(rest.size() - 4, 4, ".tmp") != 0)
    return Kind::none;
  return Kind::temp;
}

fs::path sibling(const fs::path& fin, const std::string& what) {
  return fin.parent_path() / fmt::format(".{}.cellmap-{}-{}", fin.filename().string(), what, getpid());
}

// One file a dead process staged: an old folder output it had moved aside goes back when nothing replaced it,
// anything else goes. Returns 1 for a file put back, 0 otherwise.
int clear_dead(const fs::path& staged, Kind kind, const fs::path& final_path) {
  std::error_code rc;
  if (kind == Kind::old_folder && !fs::exists(final_path, rc)) {
    fs::rename(staged, final_path, rc);
    return rc ? 0 : 1;
  }
  fs::remove_all(staged, rc);
  return 0;
}

// A run killed (SIGKILL, power) leaves its staged files beside the outputs; the next run that writes the same
// output removes them, and puts back an old folder output the dead run had moved aside but not yet replaced.
void sweep_dead(const fs::path& final_path) {
  std::error_code ec;
  const std::string name = "." + final_path.filename().string() + ".cellmap-";
  for (const auto& e : fs::directory_iterator(final_path.parent_path(), ec)) {
    const std::string entry = e.path().filename().string();
    long pid = 0;
    const Kind kind = entry.compare(0, name.size(), name) == 0 ? staged_kind(entry, pid) : Kind::none;
    if (kind == Kind::none || kind == Kind::journal || !process_gone(pid)) continue;
    clear_dead(e.path(), kind, final_path);
  }
}

struct Entry {
  fs::path fin, tmp, bak;  // bak empty: there was no earlier output
};

// Puts each earlier output back and removes what the commit had put in its place.
void roll_back(const std::vector<Entry>& entries, Recovery& r) {
  for (const auto& e : entries) {
    std::error_code ec;
    if (e.bak.empty()) {
      if (fs::exists(e.fin, ec) && fs::remove_all(e.fin, ec) > 0) ++r.removed;
    } else if (fs::exists(e.bak, ec)) {
      if (fs::is_directory(e.bak, ec) && fs::exists(e.fin, ec)) fs::remove_all(e.fin, ec);
      fs::rename(e.bak, e.fin, ec);
      if (ec) r.problems.push_back(fmt::format("cannot put the earlier {} back from {}: {}", e.fin.string(), e.bak.string(), ec.message()));
      else ++r.restored;
    }
    if (fs::remove_all(e.tmp, ec) > 0) ++r.removed;
  }
}

bool read_journal(const fs::path& path, std::vector<Entry>& out) {
  std::ifstream f(path);
  std::string line;
  if (!std::getline(f, line) || line != kJournalHead) return false;
  while (std::getline(f, line)) {
    std::istringstream fields(line);
    std::string fin, tmp, bak;
    if (!std::getline(fields, fin, '\t') || !std::getline(fields, tmp, '\t') || !std::getline(fields, bak)) return false;
    out.push_back({fin, tmp, bak == "-" ? fs::path() : fs::path(bak)});
  }
  return true;
}

void write_journal(const fs::path& path, const std::vector<Entry>& entries) {
  std::string text = std::string(kJournalHead) + "\n";
  for (const auto& e : entries)
    text += fmt::format("{}\t{}\t{}\n", e.fin.string(), e.tmp.string(), e.bak.empty() ? "-" : e.bak.string());
  const fs::path tmp = path.string() + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  bool ok = fd >= 0 && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  if (fd >= 0) ok = ::close(fd) == 0 && ok;
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    throw Error(fmt::format("cannot write the commit journal {}: {}", path.string(), std::strerror(errno)));
  }
}

}  // namespace

Staging::Staging(fs::path journal_dir) : journal_dir_(std::move(journal_dir)) {}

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

std::vector<fs::path> Staging::commit(std::size_t stop_after) {
  std::lock_guard<std::mutex> lock(mu_);
  std::vector<Entry> entries;
  for (const auto& [tmp, fin] : files_) {
    std::error_code ec;
    if (!fs::exists(tmp, ec)) throw Error(fmt::format("{}: the node that staged it wrote nothing", fin.string()));
    entries.push_back({fin, tmp, {}});
  }
  // Backups first: a hard link costs no copy, and the journal must never name a backup that does not exist.
  for (auto& e : entries) {
    std::error_code ec;
    if (fs::is_directory(e.fin, ec)) {
      if (!fs::is_empty(e.fin, ec)) e.bak = sibling(e.fin, "old");  // moved aside whole, just before its rename
      continue;
    }
    if (!fs::exists(e.fin, ec)) continue;
    e.bak = sibling(e.fin, "bak");
    fs::remove(e.bak, ec);
    fs::create_hard_link(e.fin, e.bak, ec);
    if (ec) fs::copy_file(e.fin, e.bak, ec);  // a file system without hard links
    if (ec) {
      const std::string why = ec.message();
      for (const auto& b : entries)
        if (!b.bak.empty() && !fs::is_directory(b.bak, ec)) fs::remove(b.bak, ec);
      throw Error(fmt::format("cannot keep a backup of {} while replacing it: {}", e.fin.string(), why));
    }
  }
  const fs::path journal = journal_dir_ / fmt::format(".cellmap-commit-{}.journal", getpid());
  std::error_code jec;
  fs::create_directories(journal_dir_, jec);
  write_journal(journal, entries);

  std::vector<fs::path> out;
  for (const auto& e : entries) {
    if (out.size() == stop_after) return out;
    std::error_code ec, probe;
    // A folder output (a recording) replaces the old folder whole: rename() cannot overwrite a non-empty one.
    if (!e.bak.empty() && fs::is_directory(e.fin, probe)) fs::rename(e.fin, e.bak, ec);
    if (!ec) fs::rename(e.tmp, e.fin, ec);
    if (ec) {
      const std::string why = fmt::format("cannot move {} into place: {}", e.fin.string(), ec.message());
      Recovery r;
      roll_back(entries, r);
      fs::remove(journal, ec);
      done_ = true;
      throw Error(r.problems.empty() ? why + "; every earlier output is back" : why + "; " + r.problems.front());
    }
    out.push_back(e.fin);
  }
  std::error_code ec;
  fs::remove(journal, ec);  // the commit point
  for (const auto& e : entries)
    if (!e.bak.empty()) fs::remove_all(e.bak, ec);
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

Recovery recover(const fs::path& dir) {
  Recovery r;
  std::error_code ec;
  std::vector<fs::path> journals;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    long pid = 0;
    const std::string name = e.path().filename().string();
    if (staged_kind(name, pid) == Kind::journal && process_gone(pid)) journals.push_back(e.path());
  }
  for (const auto& j : journals) {
    std::vector<Entry> entries;
    // A journal cut short was still being written: no output had been touched yet, and the sweep below
    // removes the backups and temps.
    if (j.extension() == ".journal" && read_journal(j, entries)) {
      roll_back(entries, r);
      ++r.journals;
    }
    if (r.problems.empty()) fs::remove(j, ec);
  }
  if (!r.problems.empty()) return r;  // keep the journal: what is left to undo must stay findable
  std::vector<std::pair<fs::path, Kind>> dead;  // collected first: removing while walking would break the walk
  for (auto it = fs::recursive_directory_iterator(dir, fs::directory_options::skip_permission_denied, ec);
       !ec && it != fs::recursive_directory_iterator(); it.increment(ec)) {
    // Outputs sit a few folders below --out at most; an --out pointed at a large tree must not be walked whole.
    if (it.depth() >= 3) it.disable_recursion_pending();
    long pid = 0;
    const Kind kind = staged_kind(it->path().filename().string(), pid);
    if (kind == Kind::none || !process_gone(pid)) continue;
    if (it->is_directory(ec)) it.disable_recursion_pending();
    dead.emplace_back(it->path(), kind);
  }
  for (const auto& [p, kind] : dead) {
    const std::string name = p.filename().string();
    const fs::path fin = p.parent_path() / name.substr(1, name.rfind(".cellmap-") - 1);
    const int back = clear_dead(p, kind, fin);
    r.restored += back;
    r.removed += 1 - back;
  }
  return r;
}

}  // namespace cellmap::engine
