#pragma once
// Testing a node outside a graph, for in-tree and third-party plugin tests (link cellmap::testing):
//   auto node = cellmap::testing::make_node<VoxelGridNode>("leaf: 0.01");
//   cellmap::testing::TestContext ctx;
//   ctx.set(VoxelGridNode::kCloud, cloud);         // or by the port's name: ctx.set("cloud", cloud)
//   node->run(ctx);
//   auto out = ctx.out(VoxelGridNode::kCloudOut);   // or ctx.out<PointCloud>("cloud")
// make_node sends the parameters through the validator's own conversion and range checks (the engine's
// convert_params), so a test node gets exactly what a graph's would, and a value a graph could not set fails.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "cellmap/engine/engine.hpp"
#include "cellmap/sdk.hpp"

namespace cellmap::testing {

// The engine's side of one node run: inputs set by the test, outputs and metrics kept, staged files renamed
// into place by commit() (the engine does that when the whole run succeeds).
class TestContext final : public Context {
 public:
  explicit TestContext(int threads = 2) : threads_(threads) {}
  const std::string& node_id() const override { return id_; }
  spdlog::logger& log() override;
  int threads() const override { return threads_; }
  void metric(const std::string& name, MetricValue value) override { metrics[name] = std::move(value); }
  void progress(double) override {}
  bool cancelled() const override { return false; }
  std::filesystem::path stage_file(const std::filesystem::path& final_path) override;

  // Adds one value to an input port (a port that takes several wires gets one per call).
  void set(const std::string& port, DataPtr value) { in[port].push_back(std::move(value)); }
  // The same by the node's port constant (cellmap/ports.hpp): ctx.set(VoxelGridNode::kCloud, cloud).
  template <class P, std::enable_if_t<detail::is_port<P> && detail::port_traits<P>::input, int> = 0>
  void set(const P& port, std::shared_ptr<const detail::port_type<P>> value) { set(port.name(), std::move(value)); }
  // The value written to an output port, or nullptr when the node wrote none.
  template <class T>
  std::shared_ptr<const T> out(const std::string& port) const {
    auto it = outs.find(port);
    return it == outs.end() ? nullptr : std::static_pointer_cast<const T>(it->second);
  }
  template <class T>
  std::shared_ptr<const T> out(const Output<T>& port) const { return out<T>(port.name()); }
  double real_metric(const std::string& name) const;   // a double or an integer metric
  std::int64_t int_metric(const std::string& name) const;
  void commit();

  std::map<std::string, std::vector<DataPtr>> in;
  std::map<std::string, DataPtr> outs;
  std::map<std::string, MetricValue> metrics;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged;  // temporary, final

 protected:
  std::vector<DataPtr> inputs_raw(const std::string& port) const override;
  void output_raw(const std::string& port, DataPtr value) override { outs[port] = std::move(value); }

 private:
  std::string id_ = "test";
  int threads_;
};

// Values written as the YAML a graph's `params:` holds (doubles in their shortest exact form).
std::string to_yaml(const std::map<std::string, ParamValue>& values);

// Node T from the YAML of its `params:` map (relative input paths against the working directory, output paths
// under the system temp folder). Throws Error with the validator's line for what a graph could not set, and for
// a set value the constructor never read.
template <class T>
std::unique_ptr<T> make_node(const std::string& yaml) {
  static const NodeSpec spec = node_spec<T>();
  const Params p(&spec.params, engine::convert_params(spec, yaml, std::filesystem::current_path(),
                                                      std::filesystem::temp_directory_path()));
  auto node = make_instance<T>(p);
  if (!p.unread().empty()) throw Error(spec.type + ": parameter '" + p.unread().front() + "' is set but never read");
  return node;
}
template <class T>
std::unique_ptr<T> make_node() {
  return make_node<T>(std::string());
}
template <class T>
std::unique_ptr<T> make_node(const std::map<std::string, ParamValue>& values) {
  return make_node<T>(to_yaml(values));
}

}  // namespace cellmap::testing
