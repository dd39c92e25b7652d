#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::io {

class ReadMeshNode final : public Node {
 public:
  static constexpr Output<TriangleMesh> kMesh{"mesh"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::filesystem::path path_;
  std::string format_, frame_;
};

}  // namespace cellmap::io
