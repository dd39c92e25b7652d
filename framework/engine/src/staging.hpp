#pragma once
#include <filesystem>
#include <mutex>
#include <vector>

namespace cellmap::engine {

// Output files are written under temporary names beside their final place and renamed into place together when
// the run succeeds; on failure or interrupt they are removed, so no half-written file is left and no good earlier
// file is replaced. Temp names are ".<name>.cellmap-<pid>-<n>.tmp": a run killed outright leaves them, and the
// next run staging the same output removes those of processes that no longer exist.
class Staging {
 public:
  ~Staging();
  std::filesystem::path stage(const std::filesystem::path& final_path);
  // Renames every staged file into place; returns the final paths.
  std::vector<std::filesystem::path> commit();
  void discard();
  std::vector<std::filesystem::path> finals();

 private:
  std::mutex mu_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // tmp, final
  bool done_ = false;
};

}  // namespace cellmap::engine
