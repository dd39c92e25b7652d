#include "helpers.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>

namespace iotest {

fs::path data_dir() {
  if (const char* s = std::getenv("CELLMAP_SOURCE_DIR")) {
    const fs::path p = fs::path(s) / "tests" / "data";
    if (fs::exists(p)) return p;
  }
  return fs::path("tests") / "data";
}

fs::path pcl_test(const std::string& name) { return data_dir() / "clouds" / "pcl-test" / name; }

namespace {
// Removes the temp folders when the tests end (a gtest environment: its TearDown runs inside main).
struct Cleanup : ::testing::Environment {
  std::vector<fs::path> dirs;
  void TearDown() override {
    std::error_code ec;
    for (auto& d : dirs) fs::remove_all(d, ec);
  }
};
Cleanup& cleanup() {
  static Cleanup* c = static_cast<Cleanup*>(::testing::AddGlobalTestEnvironment(new Cleanup));
  return *c;
}
}  // namespace

fs::path temp_dir(const std::string& tag) {
  std::random_device rd;
  const fs::path p = fs::temp_directory_path() / ("cellmap_io_" + tag + "_" + std::to_string(rd()));
  fs::create_directories(p);
  cleanup().dirs.push_back(p);
  return p;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream o(p, std::ios::binary);
  o << bytes;
}

int run(const std::string& cmd, std::string* output) {
  std::FILE* f = ::popen((cmd + " 2>&1").c_str(), "r");
  if (!f) return -1;
  std::string s;
  std::array<char, 4096> buf;
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), f)) > 0) s.append(buf.data(), n);
  const int rc = ::pclose(f);
  if (output) *output = s;
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace iotest
