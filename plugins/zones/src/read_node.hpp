#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::zones {

class ReadNode final : public Node {
 public:
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<ZoneSet> kZones{"zones"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

}  // namespace cellmap::zones
