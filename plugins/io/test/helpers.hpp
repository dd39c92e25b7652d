#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/sdk.hpp"

namespace iotest {

namespace fs = std::filesystem;

// tests/data from the repository root (ctest runs there; CELLMAP_SOURCE_DIR says where it is).
fs::path data_dir();
fs::path pcl_test(const std::string& name);
// A fresh empty folder under the system temp dir, removed at exit.
fs::path temp_dir(const std::string& tag);
std::string read_text(const fs::path& p);
void write_bytes(const fs::path& p, const std::string& bytes);
// The message of the cellmap::Error `f` throws, "(no error)" when it throws none.
template <class F>
std::string thrown_error(F&& f) {
  try {
    f();
  } catch (const cellmap::Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Runs a shell command; returns its exit status, its stdout+stderr in `output`.
int run(const std::string& cmd, std::string* output = nullptr);

}  // namespace iotest
