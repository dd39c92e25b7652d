#pragma once
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "moveit_scene.hpp"

namespace cellmap::zones {

class ExportMoveitNode final : public Node {
 public:
  static constexpr Input<ZoneSet> kZones{"zones"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::string scene_path_, controller_path_, scene_name_;
  std::optional<std::string> frame_;
  ExportOptions opt_;
};

}  // namespace cellmap::zones
