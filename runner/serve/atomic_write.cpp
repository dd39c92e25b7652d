#include "atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <sstream>
#include <stdexcept>
#include <string_view>

#include "cell_files.hpp"

namespace fs = std::filesystem;

namespace cellmap::serve {

namespace {

fs::path temp_beside(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".cellmap-" + std::to_string(getpid()) + ".tmp");
}

void write_synced(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path.string());
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      ::unlink(path.c_str());
      throw std::runtime_error("cannot write " + path.string());
    }
    done += static_cast<std::size_t>(n);
  }
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw std::runtime_error("cannot sync " + path.string());
  }
}

void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void rename_into_place(const fs::path& tmp, const fs::path& file) {
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot replace " + file.string());
  }
  sync_dir(file.parent_path());
}

}  // namespace

void write_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = temp_beside(file);
  write_synced(tmp, text);
  rename_into_place(tmp, file);
}

void FileSwap::add(const fs::path& file, std::string text) {
  files_.push_back({file, std::move(text), read_text(file)});
}

namespace {

constexpr std::string_view kJournal = "cellmap save journal 1\n";

// Each file as "<1 if it existed, else 0> <length> <path>\n<what it held>\n".
std::string journal_text(const std::vector<std::pair<fs::path, std::optional<std::string>>>& before) {
  std::string j(kJournal);
  for (const auto& [file, text] : before) {
    j += (text ? "1 " : "0 ") + std::to_string(text ? text->size() : 0) + " " + file.string() + "\n";
    if (text) j += *text;
    j += "\n";
  }
  return j;
}

}  // namespace

void FileSwap::commit() {
  std::vector<std::pair<fs::path, std::optional<std::string>>> before;
  for (const auto& f : files_) before.emplace_back(f.file, f.before);
  if (!files_.empty()) write_atomically(journal_, journal_text(before));
  for (const auto& f : files_) write_synced(temp_beside(f.file), f.text);
  for (const auto& f : files_) rename_into_place(temp_beside(f.file), f.file);
}

void FileSwap::finish() {
  if (files_.empty()) return;
  ::unlink(journal_.c_str());
  sync_dir(journal_.parent_path());
}

void FileSwap::undo() {
  for (const auto& f : files_) {
    if (f.before) write_atomically(f.file, *f.before);
    else ::unlink(f.file.c_str());
  }
  finish();
}

bool FileSwap::recover(const fs::path& journal) {
  const auto text = read_text(journal);
  if (!text) return false;
  const std::string& j = *text;
  const auto bad = [&] { return std::runtime_error(journal.string() + ": not a save journal; move it away to start"); };
  if (j.compare(0, kJournal.size(), kJournal) != 0) throw bad();
  std::vector<std::pair<fs::path, std::optional<std::string>>> before;
  std::size_t p = kJournal.size();
  while (p < j.size()) {
    const std::size_t eol = j.find('\n', p);
    if (eol == std::string::npos) throw bad();
    std::istringstream head(j.substr(p, eol - p));
    int existed = 0;
    std::size_t n = 0;
    std::string path;
    if (!(head >> existed >> n) || !std::getline(head >> std::ws, path) || path.empty()) throw bad();
    p = eol + 1;
    if (n + 1 > j.size() - p || j[p + n] != '\n') throw bad();
    before.emplace_back(path, existed ? std::optional<std::string>(j.substr(p, n)) : std::nullopt);
    p += n + 1;
  }
  for (const auto& [file, old] : before) {
    if (old) write_atomically(file, *old);
    else ::unlink(file.c_str());
    remove_stale_temps(file);
  }
  ::unlink(journal.c_str());
  sync_dir(journal.parent_path());
  return true;
}

void remove_stale_temps(const fs::path& file) {
  const std::string prefix = "." + file.filename().string() + ".cellmap-";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(file.parent_path(), ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && name.size() > 4 && name.compare(name.size() - 4, 4, ".tmp") == 0) fs::remove(e.path(), ec);
  }
}

}  // namespace cellmap::serve
