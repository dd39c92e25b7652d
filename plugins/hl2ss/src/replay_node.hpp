#pragma once
#include "cellmap/sdk.hpp"
#include "replay_server.hpp"

namespace cellmap::hl2ss {

class ReplayNode final : public Node {
 public:
  static constexpr Input<DepthSequence> kDepth{"depth"};
  static constexpr OptionalInput<TriangleMesh> kMesh{"mesh"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  ReplayOptions options_;
};

// A depth sequence as the device would stream it: 320x288 ranges in millimetres, the camera's pose as the rig's
// (a sequence carries camera-to-world poses only, so the extrinsics are the identity). Throws Error for a
// sequence of another size or a z-depth camera.
ReplaySource replay_source(std::shared_ptr<const DepthSequence> seq, std::shared_ptr<const TriangleMesh> mesh);

}  // namespace cellmap::hl2ss
