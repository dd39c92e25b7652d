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

// A save of several files: every new text is written and synced first, then each renamed into place; undo()
// puts back what each file held before (or removes one that did not exist).
class FileSwap {
 public:
  void add(const std::filesystem::path& file, std::string text);
  bool empty() const { return files_.empty(); }
  void commit();
  void undo();

 private:
  struct Item {
    std::filesystem::path file;
    std::string text;
    std::optional<std::string> before;
  };
  std::vector<Item> files_;
};

}  // namespace cellmap::serve
