#pragma once
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "cellmap/sdk.hpp"

namespace iotest {

namespace fs = std::filesystem;

// tests/data from the repository root (ctest runs there; CELLMAP_SOURCE_DIR says where it is).
fs::path data_dir();
fs::path pcl_test(const std::string& name);
// A fresh empty folder under the system temp dir, removed at exit.
fs::path temp_dir(const std::string& tag);
std::string read_text(const fs::path& p);
void write_bytes(const fs::path& p, const std::string& bytes);
// Runs a shell command; returns its exit status, its stdout+stderr in `output`.
int run(const std::string& cmd, std::string* output = nullptr);

// The engine's side of a node run, just enough to drive one node from a test: inputs by port, outputs and
// metrics recorded, staged files renamed into place by commit().
class TestContext final : public cellmap::Context {
 public:
  std::map<std::string, cellmap::DataPtr> in;
  std::map<std::string, cellmap::DataPtr> out;
  std::map<std::string, cellmap::MetricValue> metrics;
  std::vector<std::pair<fs::path, fs::path>> staged;

  const std::string& node_id() const override { return id_; }
  spdlog::logger& log() override;
  int threads() const override { return 2; }
  void metric(const std::string& name, cellmap::MetricValue v) override { metrics[name] = std::move(v); }
  void progress(double) override {}
  bool cancelled() const override { return false; }
  fs::path stage_file(const fs::path& final_path) override;
  void commit();
  template <class T>
  std::shared_ptr<const T> output_as(const std::string& port) const {
    auto it = out.find(port);
    return it == out.end() ? nullptr : std::static_pointer_cast<const T>(it->second);
  }
  std::int64_t int_metric(const std::string& n) const { return std::get<std::int64_t>(metrics.at(n)); }

 protected:
  std::vector<cellmap::DataPtr> inputs_raw(const std::string& port) const override;
  void output_raw(const std::string& port, cellmap::DataPtr v) override { out[port] = std::move(v); }

 private:
  std::string id_ = "test";
};

// Params for a node spec, as the engine would build them from a graph.
struct NodeParams {
  std::vector<cellmap::ParamSpec> specs;
  cellmap::Params params;
  NodeParams(const cellmap::NodeSpec& spec, std::map<std::string, cellmap::ParamValue> values)
      : specs(spec.params), params(&specs, std::move(values)) {}
};

}  // namespace iotest
