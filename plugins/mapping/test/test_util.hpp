#pragma once
#include <Eigen/Geometry>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace cellmap::mapping::test {

// tests/data from the repository root (tests run there; CELLMAP_SOURCE_DIR says where it is).
std::filesystem::path data_dir();
// An empty folder for one test, removed at the start of the next run.
std::filesystem::path fresh_dir(const std::string& name);
// The message of the cellmap::Error `f` throws; "" when it throws nothing. Other exceptions fail the test.
std::string error_of(const std::function<void()>& f);
// Copy of a file cut to `keep` bytes.
void truncate_copy(const std::filesystem::path& from, const std::filesystem::path& to, std::size_t keep);
void write_text(const std::filesystem::path& file, const std::string& text);
// 16 values of a 4x4 row by row, separated by `sep`.
std::string matrix_text(const Eigen::Matrix4d& m, const std::string& sep);

}  // namespace cellmap::mapping::test
