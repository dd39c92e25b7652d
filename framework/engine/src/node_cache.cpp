#include "cellmap/engine/node_cache.hpp"

#include <fmt/format.h>
#include <fcntl.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>

#include "node_key.hpp"
#include "value_codec.hpp"

namespace fs = std::filesystem;

namespace cellmap::engine {

bool NodeCache::current(const Entry& e) const {
  for (const auto& [path, stamp_then] : e.files)
    if (stamp(path) != stamp_then) return false;
  return true;
}

std::optional<NodeCache::Entry> NodeCache::find(const std::string& node_id, const std::string& key) const {
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = entries_.find(node_id);
    if (it != entries_.end() && it->second.key == key) {
      if (current(it->second)) return it->second;
      return std::nullopt;
    }
  }
  if (dir_.empty()) return std::nullopt;
  auto e = load(key);
  if (!e || !current(*e)) return std::nullopt;
  return e;
}

void NodeCache::store(const std::string& node_id, Entry entry) {
  if (!dir_.empty()) save(entry);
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

fs::path absolute_path(const fs::path& p) {
  std::error_code ec;
  auto a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p : a;
}

// 2: a robot's links carry on_base (session 24); 3: the robot its foot (session 25); 4: each link its surface
// shapes and the joints that move it (session 28). An older entry runs its node again.
constexpr std::string_view kMagic = "cellmap node cache 4\n";

void put_u64(std::string& s, std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); }
void put_str(std::string& s, std::string_view v) {
  put_u64(s, v.size());
  s.append(v.data(), v.size());
}

struct Cursor {
  std::string_view b;
  std::size_t p = 0;
  std::uint64_t u64() {
    if (b.size() - p < 8) throw std::runtime_error("truncated");
    std::uint64_t v;
    std::memcpy(&v, b.data() + p, 8);
    p += 8;
    return v;
  }
  std::string_view str() {
    const auto n = u64();
    if (n > b.size() - p) throw std::runtime_error("truncated");
    auto v = b.substr(p, n);
    p += n;
    return v;
  }
};

std::uint64_t checksum(std::string_view body) {
  Hasher h;
  h.bytes(body.data(), body.size());
  return h.h;
}

}  // namespace

// One file per key: the magic line, the body's length, the body (key, outputs by port with their type and
// bytes, metrics, the written files' stamps) and the body's FNV-1a, so a partial or damaged file is told apart.
void NodeCache::save(const Entry& e) const {
  std::string body;
  put_str(body, e.key);
  put_u64(body, e.outputs.size());
  for (const auto& [port, value] : e.outputs) {
    std::string bytes;
    if (!value || !encode_value(*value, bytes)) return;  // no file form: the node will run again
    put_str(body, port);
    put_str(body, value->type_name());
    put_str(body, bytes);
  }
  MetricReport m;
  m.values = e.metrics;
  std::string metrics;
  encode_value(m, metrics);
  put_str(body, metrics);
  put_u64(body, e.files.size());
  for (const auto& [path, st] : e.files) {
    put_str(body, path.string());
    put_str(body, st);
  }
  std::error_code ec;
  fs::create_directories(dir_, ec);
  const fs::path final_path = dir_ / (e.key + ".entry");
  const fs::path tmp = dir_ / fmt::format(".{}.{}.tmp", e.key, ::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    f << kMagic;
    std::string head;
    put_u64(head, body.size());
    f << head << body;
    std::string tail;
    put_u64(tail, checksum(body));
    f << tail;
    if (!f) {
      spdlog::warn("cache: cannot write {}", tmp.string());
      fs::remove(tmp, ec);
      return;
    }
  }
  fs::rename(tmp, final_path, ec);
  if (ec) {
    spdlog::warn("cache: cannot write {}: {}", final_path.string(), ec.message());
    fs::remove(tmp, ec);
  }
}

std::optional<NodeCache::Entry> NodeCache::load(const std::string& key) const {
  const fs::path path = dir_ / (key + ".entry");
  // Mapped, not read: the values are copied once, from the page cache into their own vectors.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st {};
  const std::size_t size = ::fstat(fd, &st) == 0 ? static_cast<std::size_t>(st.st_size) : 0;
  void* map = size ? ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0) : MAP_FAILED;
  ::close(fd);
  std::unique_ptr<void, std::function<void(void*)>> unmap(map == MAP_FAILED ? nullptr : map, [size](void* p) { ::munmap(p, size); });
  const std::string_view all = unmap ? std::string_view(static_cast<const char*>(map), size) : std::string_view();
  try {
    if (all.compare(0, kMagic.size(), kMagic) != 0) throw std::runtime_error("not a cache entry");
    Cursor head{all.substr(kMagic.size())};
    const auto n = head.u64();
    if (n > all.size() - kMagic.size() - 8 || all.size() - kMagic.size() - 8 - n != 8)
      throw std::runtime_error("truncated");
    const std::string_view body = all.substr(kMagic.size() + 8, n);
    std::uint64_t sum;
    std::memcpy(&sum, all.data() + all.size() - 8, 8);
    if (sum != checksum(body)) throw std::runtime_error("checksum mismatch");
    Cursor c{body};
    Entry e;
    e.key = std::string(c.str());
    if (e.key != key) throw std::runtime_error("another key's entry");
    for (auto outputs = c.u64(); outputs > 0; --outputs) {
      std::string port(c.str());
      const std::string_view type = c.str();
      e.outputs[port] = decode_value(type, c.str());
    }
    auto m = std::static_pointer_cast<const MetricReport>(decode_value(MetricReport::kType, c.str()));
    e.metrics = m->values;
    for (auto files = c.u64(); files > 0; --files) {
      fs::path p(std::string(c.str()));
      e.files.emplace_back(std::move(p), std::string(c.str()));
    }
    if (c.p != body.size()) throw std::runtime_error("bytes after the entry");
    return e;
  } catch (const std::exception& ex) {
    spdlog::warn("cache: {}: {}; the node runs again", path.string(), ex.what());
    return std::nullopt;
  }
}

std::vector<std::string> node_keys(const Plan& plan, const std::map<std::size_t, std::string>& salt) {
  std::vector<std::string> keys(plan.nodes.size());
  for (auto i : plan.order) {
    const auto& pn = plan.nodes[i];
    Hasher h;
    h.text(pn.graph->canonical());
    // The library's size and mtime too: a rebuilt plugin may compute something else under the same fingerprint.
    if (pn.reg->plugin) h.text(pn.reg->plugin->fingerprint + NodeCache::stamp(pn.reg->plugin->library));
    // Paths as absolute ones: the same graph named from another folder is the same key.
    for (const auto& [name, raw] : pn.graph->params) h.text(name + "@" + absolute_path(raw.base_dir).string());
    for (const auto& f : pn.input_files) hash_path(absolute_path(f.path), h);
    for (const auto& f : pn.output_files) h.text(absolute_path(f.path).string());
    for (const auto& [port, sources] : pn.inputs)
      for (const auto& s : sources) h.text(port + "<" + keys[s.node] + "." + s.port);
    if (auto it = salt.find(i); it != salt.end()) h.text("live:" + it->second);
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
