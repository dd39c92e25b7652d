#include "frame_store.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <map>

#include "cellmap/error.hpp"
#include "cellmap/kit/stream_recorder.hpp"

namespace cellmap::mapping {

std::string FrameStore::label(std::size_t index, const std::filesystem::path& file) const {
  const std::string name = archive.empty() ? file.string() : archive.filename().string() + ":" + file.string();
  return fmt::format("{} (frame {}, timestamp {})", name, index, items[index].timestamp);
}

namespace {

void load_one(const FrameStore& s, std::size_t index, const std::filesystem::path& file, long member,
              std::vector<std::uint16_t>& out) {
  const std::string what = s.label(index, file);
  if (s.archive.empty()) {
    load_depth_image(file, what, s.size, out, s.sixteen_bit);
    return;
  }
  if (member < 0 || static_cast<std::size_t>(member) >= s.members.size()) throw Error(what + ": not in the archive");
  const auto bytes = kit::read_tar_member(s.archive, s.members[member]);
  check_depth_image(decode_pgm(bytes.data(), bytes.size(), what, out, s.size), what, s.size, s.sixteen_bit);
}

}  // namespace

void FrameStore::load(std::size_t index, DepthImage& out) const {
  if (index >= items.size()) throw Error(fmt::format("frame {} out of range ({} frames)", index, items.size()));
  load_one(*this, index, items[index].depth, items[index].depth_member, out.depth);
  if (items[index].brightness.empty()) out.brightness.clear();
  else load_one(*this, index, items[index].brightness, items[index].brightness_member, out.brightness);
}

void attach_store(DepthSequence& seq, std::shared_ptr<const FrameStore> store) {
  seq.load = [store](std::size_t index, DepthImage& out) { store->load(index, out); };
}

}  // namespace cellmap::mapping

namespace cellmap::mapping {

std::vector<NamedFrame> group_timestamped(const std::vector<std::string>& names, const std::vector<std::string>& exts) {
  std::map<std::int64_t, NamedFrame> by_time;
  std::map<std::int64_t, std::string> ab;
  for (const auto& n : names) {
    const auto dot = n.rfind('.');
    if (dot == std::string::npos || std::find(exts.begin(), exts.end(), n.substr(dot)) == exts.end()) continue;
    std::string stem = n.substr(0, dot);
    const std::string suffix = kit::StreamRecorderLayout::kBrightnessSuffix;
    const bool is_ab =
        stem.size() > suffix.size() && stem.compare(stem.size() - suffix.size(), suffix.size(), suffix) == 0;
    if (is_ab) stem.resize(stem.size() - suffix.size());
    if (stem.empty() || stem.size() > 18 || !std::all_of(stem.begin(), stem.end(), ::isdigit)) continue;
    const std::int64_t t = std::stoll(stem);
    if (is_ab) ab[t] = n;
    else by_time[t] = NamedFrame{t, n, {}};
  }
  std::vector<NamedFrame> out;
  for (auto& [t, f] : by_time) {
    auto it = ab.find(t);
    if (it != ab.end()) f.brightness = it->second;
    out.push_back(f);
  }
  return out;
}

std::vector<std::string> list_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw Error(folder.string() + ": not a folder");
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(folder, ec))
    if (e.is_regular_file()) names.push_back(e.path().filename().string());
  if (ec) throw Error(folder.string() + ": cannot list: " + ec.message());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace cellmap::mapping
