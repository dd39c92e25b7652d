#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::io {

class ReadCloudNode final : public Node {
 public:
  static constexpr Output<PointCloud> kCloud{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, frame_;
  bool drop_nan_ = true;
  bool allow_empty_ = false;
};

}  // namespace cellmap::io
