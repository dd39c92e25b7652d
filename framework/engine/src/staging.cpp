#include "staging.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include "cellmap/error.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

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
