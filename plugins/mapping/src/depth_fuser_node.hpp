#pragma once
#include "cellmap/sdk.hpp"
#include "depth_fusion.hpp"

namespace cellmap::mapping {

class DepthFuserNode final : public Node {
 public:
  static constexpr Input<DepthSequence> kDepth{"depth"};
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static constexpr Output<ScanSet> kScans{"scans"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  enum class Calibrate { Off, Floor, Auto };
  // The calibration's field, or none with why, as `auto` goes on without it; the bias to take off per pixel.
  std::vector<float> calibrate(Context& ctx, std::shared_ptr<const DepthSequence>& seq);
  void report_field(Context& ctx, const DepthSequence& seq, const BiasField& field);

  FusionOptions options_;
  RangeBias given_;
  int frame_step_ = 1;
  Calibrate calibrate_ = Calibrate::Off;
  bool level_poses_ = true, offset_set_ = false, edge_set_ = false;
  Eigen::Vector3d up_{0, 1, 0};
};

}  // namespace cellmap::mapping
