#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::io {

class ReadOctomapNode final : public Node {
 public:
  static constexpr Output<OccupancyMap> kMap{"map"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_, pose_;
  std::string format_;
  std::optional<std::string> frame_;
};

}  // namespace cellmap::io
