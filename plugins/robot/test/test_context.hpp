#pragma once
#include <map>
#include <string>
#include <vector>

#include "cellmap/sdk.hpp"

namespace cellmap::robot::test {

// Runs one node outside the engine: inputs are set by the test, outputs and metrics collected.
class TestContext final : public Context {
 public:
  TestContext();
  const std::string& node_id() const override { return id_; }
  spdlog::logger& log() override;
  int threads() const override { return 2; }
  void metric(const std::string& name, MetricValue value) override { metrics[name] = std::move(value); }
  void progress(double) override {}
  bool cancelled() const override { return false; }
  std::filesystem::path stage_file(const std::filesystem::path& final_path) override { return final_path; }

  void set_input(const std::string& port, DataPtr v) { in[port] = {std::move(v)}; }
  template <class T>
  std::shared_ptr<const T> out(const std::string& port) const {
    auto it = outs.find(port);
    if (it == outs.end()) return nullptr;
    return std::static_pointer_cast<const T>(it->second);
  }
  double real_metric(const std::string& name) const;

  std::map<std::string, std::vector<DataPtr>> in;
  std::map<std::string, DataPtr> outs;
  std::map<std::string, MetricValue> metrics;

 protected:
  std::vector<DataPtr> inputs_raw(const std::string& port) const override;
  void output_raw(const std::string& port, DataPtr value) override { outs[port] = std::move(value); }

 private:
  std::string id_ = "node";
};

// Params as the engine would hand them: the node's spec plus the values a graph sets.
struct ParamsFor {
  std::vector<ParamSpec> specs;
  Params params;
  ParamsFor(const NodeSpec& spec, std::map<std::string, ParamValue> values)
      : specs(spec.params), params(&specs, std::move(values)) {}
  ParamsFor(const ParamsFor&) = delete;
};

}  // namespace cellmap::robot::test
