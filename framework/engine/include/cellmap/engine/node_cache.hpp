#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cellmap/data.hpp"
#include "cellmap/types/metrics.hpp"

namespace cellmap::engine {

// The values a node published, remembered under a key made of the node's type and plugin build, its parameter
// values, the content of the files it reads and its inputs' keys (so a key stands for the content of everything
// upstream). A run that finds a node's key here publishes the remembered values instead of running the node:
// after one file changes, only the nodes it feeds run again. In memory, for one process (`cellmap serve`, or a
// caller running a graph several times); one entry per node id, the latest. With a folder (`cellmap run --cache
// DIR`) each entry whose values all have a file form is also kept there, one file per key, and found again by a
// later process. A file that is not one whole entry (truncated, corrupt, another key) is a miss with a warning.
class NodeCache {
 public:
  NodeCache() = default;
  explicit NodeCache(std::filesystem::path dir) : dir_(std::move(dir)) {}

  struct Entry {
    std::string key;
    std::map<std::string, DataPtr> outputs;
    std::vector<std::pair<std::string, MetricValue>> metrics;  // the node's report figures, shown again on a hit
    // A node that writes files is a hit only while those files are as its run left them.
    std::vector<std::pair<std::filesystem::path, std::string>> files;  // path, size+mtime stamp
  };

  std::optional<Entry> find(const std::string& node_id, const std::string& key) const;
  void store(const std::string& node_id, Entry entry);
  std::size_t size() const;

  // "size:mtime" of a file, or "" when it does not exist.
  static std::string stamp(const std::filesystem::path& p);

 private:
  std::optional<Entry> load(const std::string& key) const;
  void save(const Entry& entry) const;
  bool current(const Entry& e) const;

  std::filesystem::path dir_;
  mutable std::mutex mu_;
  std::map<std::string, Entry> entries_;
};

}  // namespace cellmap::engine
