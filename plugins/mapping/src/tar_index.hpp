#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::mapping {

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

// A ustar archive of (name, bytes) pairs, for tests and synthetic recordings.
void write_tar(const std::filesystem::path& archive,
               const std::vector<std::pair<std::string, std::vector<unsigned char>>>& files);

}  // namespace cellmap::mapping
