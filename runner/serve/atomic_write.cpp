#include "atomic_write.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <stdexcept>

#include "cell_files.hpp"

namespace fs = std::filesystem;

namespace cellmap::serve {

namespace {

fs::path temp_beside(const fs::path& file) {
  return file.parent_path() / ("." + file.filename().string() + ".cellmap-" + std::to_string(getpid()) + ".tmp");
}

void write_synced(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + path.string());
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) {
      ::close(fd);
      ::unlink(path.c_str());
      throw std::runtime_error("cannot write " + path.string());
    }
    done += static_cast<std::size_t>(n);
  }
  const bool ok = ::fsync(fd) == 0;
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw std::runtime_error("cannot sync " + path.string());
  }
}

void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

void rename_into_place(const fs::path& tmp, const fs::path& file) {
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    ::unlink(tmp.c_str());
    throw std::runtime_error("cannot replace " + file.string());
  }
  sync_dir(file.parent_path());
}

}  // namespace

void write_atomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = temp_beside(file);
  write_synced(tmp, text);
  rename_into_place(tmp, file);
}

void FileSwap::add(const fs::path& file, std::string text) {
  files_.push_back({file, std::move(text), read_text(file)});
}

void FileSwap::commit() {
  for (const auto& f : files_) write_synced(temp_beside(f.file), f.text);
  for (const auto& f : files_) rename_into_place(temp_beside(f.file), f.file);
}

void FileSwap::undo() {
  for (const auto& f : files_) {
    if (f.before) write_atomically(f.file, *f.before);
    else ::unlink(f.file.c_str());
  }
}

}  // namespace cellmap::serve
