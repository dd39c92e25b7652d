#pragma once
#include <set>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class ApplyZonesNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kOccupancy{"occupancy"};
  static constexpr Input<ZoneSet> kZones{"zones"};
  static constexpr Output<OccupancyMap> kOccupancyOut{"occupancy"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::set<Zone::Kind> kinds_;
};

}  // namespace cellmap::occupancy
