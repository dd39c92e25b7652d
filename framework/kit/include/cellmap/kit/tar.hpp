#pragma once
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::kit {

struct TarMember {
  std::string name;  // without any leading folders
  std::uint64_t offset = 0;  // of the data, from the start of the archive
  std::uint64_t size = 0;
};

// Regular files of a ustar/GNU/POSIX tar archive, found by reading only the 512-byte headers. Throws Error
// naming the archive and the member for a bad checksum, a bad size field or an archive cut short.
std::vector<TarMember> index_tar(const std::filesystem::path& archive);

// The member's bytes; thread-safe (opens its own stream).
std::vector<unsigned char> read_tar_member(const std::filesystem::path& archive, const TarMember& member);

// A POSIX ustar archive written member by member, as the HoloLens's Io::Tarball writes a StreamRecorder
// recording (flat member names, below 100 bytes). close() writes the end blocks and throws Error when a write
// failed; a writer destroyed unclosed leaves an archive without them.
class TarWriter {
 public:
  explicit TarWriter(const std::filesystem::path& file);
  void add(const std::string& name, const void* data, std::size_t size);
  void add(const std::string& name, const std::string& data) { add(name, data.data(), data.size()); }
  void close();
  ~TarWriter();
  TarWriter(const TarWriter&) = delete;
  TarWriter& operator=(const TarWriter&) = delete;

 private:
  std::FILE* f_ = nullptr;
  std::filesystem::path path_;
};

// A ustar archive of (name, bytes) pairs, for tests and synthetic recordings.
void write_tar(const std::filesystem::path& archive,
               const std::vector<std::pair<std::string, std::vector<unsigned char>>>& files);

}  // namespace cellmap::kit
