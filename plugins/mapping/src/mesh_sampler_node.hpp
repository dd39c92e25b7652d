#pragma once
#include <cstdint>
#include <optional>

#include "cellmap/sdk.hpp"
#include "mesh_sampling.hpp"

namespace cellmap::mapping {

class MeshSamplerNode final : public Node {
 public:
  static constexpr Input<TriangleMesh> kMesh{"mesh"};
  static constexpr Output<PointCloud> kCloud{"cloud"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  bool count_mode_ = true;
  std::optional<std::size_t> count_;
  double density_ = 0;
  SampleOptions options_;
};

}  // namespace cellmap::mapping
