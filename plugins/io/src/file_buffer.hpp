#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>

#include "cellmap/error.hpp"

namespace cellmap::io {

// A whole input file, memory-mapped read-only: the readers parse it in place without a copy.
class FileBuffer {
 public:
  // Throws Error "PATH: no such file" / "PATH: cannot open: reason".
  explicit FileBuffer(const std::filesystem::path& path);
  ~FileBuffer();
  FileBuffer(const FileBuffer&) = delete;
  FileBuffer& operator=(const FileBuffer&) = delete;

  const char* data() const { return data_; }
  std::size_t size() const { return size_; }
  std::string_view view() const { return {data_, size_}; }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  void* map_ = nullptr;
};

// One-line errors in the codebase's shape: "FILE: line N: what" or "FILE: what".
[[noreturn]] void fail(const std::string& file, const std::string& what);
[[noreturn]] void fail_line(const std::string& file, int line, const std::string& what);

// Walks a text region line by line, counting lines from `first_line`.
class LineCursor {
 public:
  LineCursor(const char* begin, const char* end, int first_line = 1)
      : p_(begin), end_(end), next_line_(first_line) {}
  // False at the end; `line` excludes the terminator and a trailing '\r'.
  bool next(std::string_view& line) {
    if (p_ >= end_) return false;
    const char* nl = static_cast<const char*>(std::memchr(p_, '\n', end_ - p_));
    const char* stop = nl ? nl : end_;
    const char* e = stop;
    if (e > p_ && e[-1] == '\r') --e;
    line = std::string_view(p_, e - p_);
    p_ = nl ? nl + 1 : end_;
    line_no_ = next_line_++;
    return true;
  }
  int line_no() const { return line_no_; }  // of the line last returned
  const char* position() const { return p_; }

 private:
  const char* p_;
  const char* end_;
  int next_line_;
  int line_no_ = 0;
};

// Splits on spaces and tabs.
class Tokens {
 public:
  explicit Tokens(std::string_view s) : s_(s) {}
  bool next(std::string_view& tok) {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
    if (i_ >= s_.size()) return false;
    std::size_t j = i_;
    while (j < s_.size() && s_[j] != ' ' && s_[j] != '\t') ++j;
    tok = s_.substr(i_, j - i_);
    i_ = j;
    return true;
  }
  std::string_view rest() const {
    std::size_t i = i_;
    while (i < s_.size() && (s_[i] == ' ' || s_[i] == '\t')) ++i;
    return s_.substr(i);
  }

 private:
  std::string_view s_;
  std::size_t i_ = 0;
};

std::string_view trim(std::string_view s);

template <class T>
inline T load_le(const char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <class T>
inline T load_be(const char* p) {
  char b[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) b[i] = p[sizeof(T) - 1 - i];
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

}  // namespace cellmap::io

namespace cellmap::io {

// A file being written; every failure (open, short write, close) is an Error naming it.
class OutFile {
 public:
  explicit OutFile(const std::filesystem::path& path);
  ~OutFile();
  OutFile(const OutFile&) = delete;
  OutFile& operator=(const OutFile&) = delete;
  void write(const void* p, std::size_t n);
  void write(std::string_view s) { write(s.data(), s.size()); }
  // Flushes and closes; a write error that shows only now is reported here.
  void close();
  const std::string& name() const { return name_; }

 private:
  std::string name_;
  std::FILE* f_ = nullptr;
};

}  // namespace cellmap::io
