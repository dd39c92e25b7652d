#include "test_util.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::mapping::test {

std::filesystem::path data_dir() {
  const char* src = std::getenv("CELLMAP_SOURCE_DIR");
  const std::filesystem::path root = src ? std::filesystem::path(src) : std::filesystem::current_path();
  return root / "tests" / "data";
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("test_mapping_{}", getuid()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const cellmap::Error& e) {
    return e.what();
  }
  return {};
}

void truncate_copy(const std::filesystem::path& from, const std::filesystem::path& to, std::size_t keep) {
  std::ifstream in(from, std::ios::binary);
  std::vector<char> bytes(keep);
  in.read(bytes.data(), static_cast<std::streamsize>(keep));
  std::ofstream out(to, std::ios::binary);
  out.write(bytes.data(), in.gcount());
}

void write_text(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file);
  out << text;
}

std::string matrix_text(const Eigen::Matrix4d& m, const std::string& sep) {
  std::string s;
  for (int k = 0; k < 16; ++k) s += (k ? sep : "") + fmt::format("{:.17g}", m(k / 4, k % 4));
  return s;
}

}  // namespace cellmap::mapping::test
