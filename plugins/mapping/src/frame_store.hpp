#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cellmap/kit/tar.hpp"
#include "cellmap/types/depth.hpp"
#include "image_io.hpp"

namespace cellmap::mapping {

// Where each frame's pixels live (plain files, or members of one tar archive), so a DepthSequence can load
// frames on demand from any thread.
struct FrameStore {
  struct Item {
    std::filesystem::path depth;       // file, or member name inside `archive`
    std::filesystem::path brightness;  // empty: no active-brightness image
    std::int64_t timestamp = 0;
    long depth_member = -1;  // index into `members` when archived
    long brightness_member = -1;
  };
  std::filesystem::path archive;  // empty: items name plain files
  std::vector<kit::TarMember> members;
  std::vector<Item> items;
  ImageSize size;
  // StreamRecorder's depth and brightness frames are 16-bit: an 8-bit one is some other picture.
  bool sixteen_bit = false;

  // Fills out.depth (and out.brightness when the frame has one); Error "<file> (frame i, timestamp t): ...".
  void load(std::size_t index, DepthImage& out) const;
  std::string label(std::size_t index, const std::filesystem::path& file) const;
};

// Sets seq.load to read from a shared store.
void attach_store(DepthSequence& seq, std::shared_ptr<const FrameStore> store);

}  // namespace cellmap::mapping

namespace cellmap::mapping {

// Names "<digits>.<ext>" (depth) and "<digits>_ab.<ext>" (active brightness) grouped by timestamp, sorted;
// other names are ignored. A brightness image without its depth image is ignored too.
struct NamedFrame {
  std::int64_t timestamp = 0;
  std::string depth;
  std::string brightness;
};
std::vector<NamedFrame> group_timestamped(const std::vector<std::string>& names, const std::vector<std::string>& exts);

// Regular file names in a folder; throws Error when it is not a folder.
std::vector<std::string> list_folder(const std::filesystem::path& folder);

}  // namespace cellmap::mapping
