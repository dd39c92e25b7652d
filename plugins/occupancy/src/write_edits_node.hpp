#pragma once
#include <string>

#include "cellmap/sdk.hpp"

namespace cellmap::occupancy {

class WriteEditsNode final : public Node {
 public:
  static constexpr Input<VoxelEditSet> kVoxelEdits{"voxel_edits"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

}  // namespace cellmap::occupancy
