#pragma once
#include "cellmap/sdk.hpp"
#include "depth_folder_reader.hpp"

namespace cellmap::mapping {

class ReadDepthFolderNode final : public Node {
 public:
  static constexpr Output<DepthSequence> kDepth{"depth"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  DepthFolderOptions options_;
  double pace_ = 0;
  double rate_ = 30;  // frames a second, for pace_: the folder holds no times
};

}  // namespace cellmap::mapping
