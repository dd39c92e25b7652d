#pragma once
// What every fuzz target shares: the input written as a file (the readers take paths, as the nodes call them),
// and the rule a reader must keep: return, or throw cellmap::Error. Anything else (another exception, a crash,
// a sanitizer report, an allocation over libFuzzer's -malloc_limit_mb) is a finding.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "cellmap/error.hpp"

namespace cellmap::fuzz {

// A folder of this process's own (tmpfs when there is one, so a run does not wear the disk).
inline const std::filesystem::path& scratch() {
  static const std::filesystem::path dir = [] {
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::is_directory("/dev/shm", ec)
                                           ? std::filesystem::path("/dev/shm")
                                           : std::filesystem::temp_directory_path();
    auto d = base / ("cellmap-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::filesystem::path write_file(const std::filesystem::path& path, const void* data, std::size_t size) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

inline std::filesystem::path write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  return write_file(scratch() / name, data, size);
}

template <class F>
void refused_or_read(F&& f) {
  try {
    f();
  } catch (const cellmap::Error&) {
  }
}

}  // namespace cellmap::fuzz
