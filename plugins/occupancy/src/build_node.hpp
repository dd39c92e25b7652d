#pragma once
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "tree_ops.hpp"

namespace cellmap::occupancy {

class BuildNode final : public Node {
 public:
  static constexpr OptionalInput<PointCloud> kCloud{"cloud"};
  static constexpr OptionalInput<ScanSet> kScans{"scans"};
  static constexpr Output<OccupancyMap> kOccupancy{"occupancy"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool raycast_ = false;
  double leaf_ = 0.05;
  SensorModel model_;
  double max_range_ = -1.0;
  double keep_radius_ = 0;
  double base_snap_ = 0;
  std::optional<std::string> frame_;
};

}  // namespace cellmap::occupancy
