#pragma once
#include <filesystem>
#include <optional>

#include "cellmap/sdk.hpp"

namespace cellmap::eval {

// eval.referencing: error of a referencing transform against the true one.
class ReferencingNode final : public Node {
 public:
  static constexpr Input<RigidTransform> kTransform{"transform"};
  static constexpr OptionalInput<RigidTransform> kTruth{"truth"};
  static constexpr Output<MetricReport> kMetrics{"metrics"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::optional<std::filesystem::path> truth_file_;
  bool y_up_ = false;
  bool invert_ = false;
};

}  // namespace cellmap::eval
