#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"
#include "cloud_format.hpp"

namespace cellmap::io {

class WriteCloudNode final : public Node {
 public:
  static constexpr Input<PointCloud> kCloud{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;

 private:
  const CloudFormat* resolved_format() const;

  std::filesystem::path path_;
  std::string format_, encoding_;
};

}  // namespace cellmap::io
