#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class PadNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kOccupancy{"occupancy"};
  static constexpr Output<OccupancyMap> kOccupancyOut{"occupancy"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  int levels_ = 1;
};

}  // namespace cellmap::occupancy
