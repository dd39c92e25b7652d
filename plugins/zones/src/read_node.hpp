#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::zones {

class ReadNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

}  // namespace cellmap::zones
