#pragma once
#include <cstddef>
#include <filesystem>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

namespace cellmap::engine {

// Output files are written under temporary names beside their final place and put in place together when the run
// succeeds; on failure or interrupt they are removed, so no half-written file is left and no good earlier file is
// replaced. Temp names are ".<name>.cellmap-<pid>-<n>.tmp".
//
// Putting several files in place is one rename each, so a kill between two renames would leave a mix of old and
// new outputs. The commit is therefore a transaction with a roll-back journal: each earlier output is first
// hard-linked to ".<name>.cellmap-bak-<pid>", then ".cellmap-commit-<pid>.journal" is written (and fsync'd) in
// the journal folder, then the renames run, then the journal is removed (the commit point) and the backups with
// it. A process killed anywhere before the commit point leaves a journal; recover() (run at the start of every
// run into that folder, and by `cellmap recover`) puts every earlier output back byte for byte and removes what
// the dead run wrote.
class Staging {
 public:
  explicit Staging(std::filesystem::path journal_dir);
  ~Staging();
  std::filesystem::path stage(const std::filesystem::path& final_path);
  // Puts every staged file in place; returns the final paths. `stop_after` (tests only) returns after that many
  // renames, as a process killed there would leave the folder.
  std::vector<std::filesystem::path> commit(std::size_t stop_after = std::numeric_limits<std::size_t>::max());
  void discard();
  std::vector<std::filesystem::path> finals();

 private:
  std::filesystem::path journal_dir_;
  std::mutex mu_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files_;  // tmp, final
  bool done_ = false;
};

struct Recovery {
  int journals = 0;    // interrupted commits rolled back
  int restored = 0;    // earlier outputs put back
  int removed = 0;     // files of dead runs removed (their outputs without an earlier file, temps, backups)
  std::vector<std::string> problems;  // what could not be undone, one line each
};

// Rolls back the interrupted commits of dead processes recorded in `dir`, then removes the staged files dead
// processes left anywhere below it. Running it again, or after a kill during it, is safe.
Recovery recover(const std::filesystem::path& dir);

}  // namespace cellmap::engine
