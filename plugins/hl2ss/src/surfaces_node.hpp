#pragma once
#include "cellmap/sdk.hpp"
#include "client.hpp"

namespace cellmap::hl2ss {

class SurfacesNode final : public Node {
 public:
  static constexpr Output<TriangleMesh> kMesh{"mesh"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  Endpoint at_{"127.0.0.1", kSpatialMappingPort, Seconds(5.0)};
  Volume volume_;
  double triangles_per_m3_ = 1000;
};

}  // namespace cellmap::hl2ss
