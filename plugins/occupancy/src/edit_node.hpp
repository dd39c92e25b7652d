#pragma once
#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class EditNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool strict_ = true;
};

}  // namespace cellmap::occupancy
