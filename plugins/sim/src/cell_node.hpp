#pragma once
#include <filesystem>
#include <string>

#include "cellmap/sdk.hpp"
#include "simulate.hpp"

namespace cellmap::sim {

// sim.cell: a synthetic work cell seen by a HoloLens 2 walking around it.
class CellNode final : public Node {
 public:
  static constexpr OptionalInput<RobotModel> kRobot{"robot"};
  static constexpr Output<DepthSequence> kDepth{"depth"};
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static constexpr Output<TriangleMesh> kMesh{"mesh"};
  static constexpr Output<TriangleMesh> kSpatialMesh{"spatial_mesh"};
  static constexpr Output<RigidTransform> kTransform{"transform"};
  static constexpr Output<ZoneSet> kObjects{"objects"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;

 private:
  std::filesystem::path description_;
  SimParams sim_;
  RecordingLayout layout_ = RecordingLayout::Folder;
  bool write_files_ = true;
  std::string recording_, spatial_mesh_, gt_mesh_, gt_cloud_, gt_pose_, gt_objects_;
};

}  // namespace cellmap::sim
