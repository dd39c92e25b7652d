#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::zones {

class WriteNode final : public Node {
 public:
  static constexpr Input<ZoneSet> kZones{"zones"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

}  // namespace cellmap::zones
