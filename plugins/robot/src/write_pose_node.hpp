#pragma once
#include <filesystem>

#include "cellmap/sdk.hpp"

namespace cellmap::robot {

// robot.write_pose: the registered base pose, and the map -> base transform, as YAML and JSON.
class WritePoseNode final : public Node {
 public:
  static constexpr Input<RigidTransform> kTransform{"transform"};
  static constexpr OptionalInput<MetricReport> kQuality{"quality"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path yaml_, json_;
};

}  // namespace cellmap::robot
