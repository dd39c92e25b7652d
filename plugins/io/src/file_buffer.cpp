#include "file_buffer.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fmt/format.h>

namespace cellmap::io {

FileBuffer::FileBuffer(const std::filesystem::path& path) : name_(path.string()) {
  const int fd = ::open(name_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) fail(name_, "no such file");
    fail(name_, std::string("cannot open: ") + std::strerror(errno));
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(name_, "not a regular file");
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ > 0) {
    void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int e = errno;
      ::close(fd);
      fail(name_, std::string("cannot map: ") + std::strerror(e));
    }
    ::madvise(m, size_, MADV_SEQUENTIAL);
    map_ = m;
    data_ = static_cast<const char*>(m);
  } else {
    data_ = "";
  }
  ::close(fd);
}

FileBuffer::~FileBuffer() {
  if (map_) ::munmap(map_, size_);
}

// No Location: the engine would print it in front of a message that already names the file.
void fail(const std::string& file, const std::string& what) { throw Error(fmt::format("{}: {}", file, what)); }

void fail_line(const std::string& file, int line, const std::string& what) {
  throw Error(fmt::format("{}: line {}: {}", file, line, what));
}

std::string_view trim(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && (s[b] == ' ' || s[b] == '\t' || s[b] == '\r' || s[b] == '\n')) ++b;
  while (e > b && (s[e - 1] == ' ' || s[e - 1] == '\t' || s[e - 1] == '\r' || s[e - 1] == '\n')) --e;
  return s.substr(b, e - b);
}

}  // namespace cellmap::io

namespace cellmap::io {

OutFile::OutFile(const std::filesystem::path& path) : name_(path.string()) {
  f_ = std::fopen(name_.c_str(), "wb");
  if (!f_) fail(name_, std::string("cannot create: ") + std::strerror(errno));
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 20);
}

OutFile::~OutFile() {
  if (f_) std::fclose(f_);
}

void OutFile::write(const void* p, std::size_t n) {
  if (n && std::fwrite(p, 1, n, f_) != n) fail(name_, std::string("cannot write: ") + std::strerror(errno));
}

void OutFile::close() {
  if (!f_) return;
  const bool bad = std::ferror(f_) != 0;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (bad || rc != 0) fail(name_, std::string("cannot write: ") + std::strerror(errno));
}

}  // namespace cellmap::io
