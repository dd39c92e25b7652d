#include "cellmap/engine/node_cache.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>

#include "node_key.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

std::optional<NodeCache::Entry> NodeCache::find(const std::string& node_id, const std::string& key) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = entries_.find(node_id);
  if (it == entries_.end() || it->second.key != key) return std::nullopt;
  for (const auto& [path, stamp_then] : it->second.files)
    if (stamp(path) != stamp_then) return std::nullopt;
  return it->second;
}

void NodeCache::store(const std::string& node_id, Entry entry) {
  std::lock_guard<std::mutex> lock(mu_);
  entries_[node_id] = std::move(entry);
}

std::size_t NodeCache::size() const {
  std::lock_guard<std::mutex> lock(mu_);
  return entries_.size();
}

std::string NodeCache::stamp(const fs::path& p) {
  std::error_code ec;
  const auto size = fs::file_size(p, ec);
  if (ec) return {};
  const auto t = fs::last_write_time(p, ec);
  if (ec) return {};
  return fmt::format("{}:{}", size, t.time_since_epoch().count());
}

namespace {

struct Hasher {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const char* p, std::size_t n) {
    // FNV-1a over 8-byte words: a content key, not a defence against crafted collisions.
    std::size_t i = 0;
    for (; i + 8 <= n; i += 8) {
      std::uint64_t w;
      std::memcpy(&w, p + i, 8);
      h = (h ^ w) * 1099511628211ull;
    }
    for (; i < n; ++i) h = (h ^ static_cast<unsigned char>(p[i])) * 1099511628211ull;
  }
  void text(const std::string& s) {
    bytes(s.data(), s.size());
    h = (h ^ 0xff) * 1099511628211ull;  // a separator, so "ab"+"c" differs from "a"+"bc"
  }
};

// Files up to this size are hashed by content; larger ones (recordings, big meshes) by size and mtime, which
// costs nothing and changes whenever they are rewritten.
constexpr std::uintmax_t kHashLimit = 64u << 20;

void hash_path(const fs::path& p, Hasher& h) {
  std::error_code ec;
  h.text(p.string());
  if (fs::is_directory(p, ec)) {
    std::vector<fs::path> entries;
    for (const auto& e : fs::recursive_directory_iterator(p, ec)) entries.push_back(e.path());
    std::sort(entries.begin(), entries.end());
    for (const auto& e : entries) h.text(e.string() + "=" + NodeCache::stamp(e));
    return;
  }
  const auto size = fs::file_size(p, ec);
  if (ec) return h.text("missing");
  if (size > kHashLimit) return h.text(NodeCache::stamp(p));
  std::ifstream f(p, std::ios::binary);
  std::vector<char> buf(1 << 20);
  while (f) {
    f.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    h.bytes(buf.data(), static_cast<std::size_t>(f.gcount()));
  }
}

}  // namespace

std::vector<std::string> node_keys(const Plan& plan) {
  std::vector<std::string> keys(plan.nodes.size());
  for (auto i : plan.order) {
    const auto& pn = plan.nodes[i];
    Hasher h;
    h.text(pn.graph->canonical());
    if (pn.reg->plugin) h.text(pn.reg->plugin->fingerprint);
    for (const auto& [name, raw] : pn.graph->params) h.text(name + "@" + raw.base_dir.string());
    for (const auto& f : pn.input_files) hash_path(f.path, h);
    for (const auto& f : pn.output_files) h.text(f.path.string());
    for (const auto& [port, sources] : pn.inputs)
      for (const auto& s : sources) h.text(port + "<" + keys[s.node] + "." + s.port);
    keys[i] = fmt::format("{:016x}", h.h);
  }
  return keys;
}

void remember(const Plan& plan, RunResult& rr, NodeCache& cache) {
  for (auto& [i, entry] : rr.fresh) {
    for (const auto& f : plan.nodes[i].output_files) entry.files.emplace_back(f.path, NodeCache::stamp(f.path));
    cache.store(plan.nodes[i].graph->id, std::move(entry));
  }
  rr.fresh.clear();
}

}  // namespace cellmap::engine
