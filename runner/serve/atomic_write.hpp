#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cellmap::serve {

// Writes `text` to a temporary file beside `file`, flushes it to disk, and renames it into place, so a crash
// leaves either the old file or the new one, never a part. Throws std::runtime_error naming the file.
void write_atomically(const std::filesystem::path& file, const std::string& text);

// A save of several files, whole or not at all even across a crash: commit() first writes a journal of what each
// file held (itself atomically), then writes and syncs every new text and renames each into place; finish()
// removes the journal once the save is whole; undo() puts back what each file held (or removes one that did
// not exist) and removes the journal. A journal found at start is a save that a crash cut short: recover()
// puts the files back as they were before it.
class FileSwap {
 public:
  explicit FileSwap(std::filesystem::path journal) : journal_(std::move(journal)) {}
  void add(const std::filesystem::path& file, std::string text);
  bool empty() const { return files_.empty(); }
  void commit();
  void finish();
  void undo();

  // Undoes the interrupted save `journal` holds and removes it; false when there is no journal. Throws
  // std::runtime_error naming the journal when it is not one.
  static bool recover(const std::filesystem::path& journal);

 private:
  struct Item {
    std::filesystem::path file;
    std::string text;
    std::optional<std::string> before;
  };
  std::filesystem::path journal_;
  std::vector<Item> files_;
};

// Removes the temporary files that a process killed while writing `file` left beside it.
void remove_stale_temps(const std::filesystem::path& file);

}  // namespace cellmap::serve
