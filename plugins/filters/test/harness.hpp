#pragma once
// A real Context for calling a node's run() in a test: inputs are handed in, outputs and metrics collected.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "cellmap/sdk.hpp"

namespace cellmap::filters::test {

class Harness final : public Context {
 public:
  explicit Harness(int threads = 2);
  const std::string& node_id() const override { return id_; }
  spdlog::logger& log() override;
  int threads() const override { return threads_; }
  void metric(const std::string& name, MetricValue value) override { metrics[name] = std::move(value); }
  void progress(double) override {}
  bool cancelled() const override { return false; }
  std::filesystem::path stage_file(const std::filesystem::path& p) override { return p; }

  void set(const std::string& port, DataPtr v) { in_[port].push_back(std::move(v)); }
  template <class T>
  std::shared_ptr<const T> out(const std::string& port) const {
    return std::static_pointer_cast<const T>(out_.at(port));
  }
  std::map<std::string, MetricValue> metrics;

 protected:
  std::vector<DataPtr> inputs_raw(const std::string& port) const override {
    auto it = in_.find(port);
    return it == in_.end() ? std::vector<DataPtr>{} : it->second;
  }
  void output_raw(const std::string& port, DataPtr value) override { out_[port] = std::move(value); }

 private:
  std::string id_ = "test";
  int threads_;
  std::map<std::string, std::vector<DataPtr>> in_;
  std::map<std::string, DataPtr> out_;
};

// Builds a node of type T from graph-style values, checking that every set value was read.
template <class T>
std::unique_ptr<T> make_node(const std::map<std::string, ParamValue>& values) {
  static const auto spec = T::spec();
  Params p(&spec.params, values);
  auto node = std::make_unique<T>(p);
  if (!p.unread().empty()) throw Error("unread parameter " + p.unread().front());
  return node;
}

// A PCL test cloud, NaNs removed, as PCL and as our type. `name` is relative to tests/data/clouds/pcl-test.
struct TestCloud {
  pcl::PointCloud<pcl::PointXYZ>::Ptr pcl;
  PointCloud ours;
};
TestCloud load_test_cloud(const std::string& name);
std::string data_dir();

}  // namespace cellmap::filters::test
