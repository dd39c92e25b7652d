#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::io {

class WriteOctomapNode final : public Node {
 public:
  static constexpr Input<OccupancyMap> kMap{"map"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;

 private:
  std::string resolved_format() const;  // format, or the path's extension for auto; empty when neither tells

  std::filesystem::path path_;
  std::string format_;
};

}  // namespace cellmap::io
