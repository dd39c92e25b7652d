#pragma once
#include <set>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class ApplyZonesNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::set<Zone::Kind> kinds_;
};

}  // namespace cellmap::occupancy
