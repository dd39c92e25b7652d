#pragma once
#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"
#include "transform.hpp"

namespace cellmap::filters {

class TransformNode final : public FrameNode {
 public:
  static constexpr OptionalInput<PointCloud> kCloud{"cloud"};
  static constexpr OptionalInput<TriangleMesh> kMesh{"mesh"};
  static constexpr OptionalInput<ScanSet> kScans{"scans"};
  static constexpr OptionalInput<RigidTransform> kTransform{"transform"};
  static constexpr Output<PointCloud> kCloudOut{"cloud"};
  static constexpr Output<TriangleMesh> kMeshOut{"mesh"};
  static constexpr Output<ScanSet> kScansOut{"scans"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void initialize();
  void run(Context& ctx) override;
  void begin(Context&) override {}
  void add(Context& ctx) override;
  void snapshot(Context& ctx, bool last) override;
  // The transform from the parameters alone: given * preset.
  const Eigen::Isometry3d& transform() const { return transform_; }

 private:
  struct Moved {
    std::shared_ptr<PointCloud> cloud;
    std::shared_ptr<TriangleMesh> mesh;
    std::shared_ptr<ScanSet> scans;
  };
  Moved move(Context& ctx) const;
  Eigen::Isometry3d preset_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d translation_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy_ = Eigen::Vector3d::Zero();
  std::optional<Eigen::Quaterniond> quaternion_;
  bool quaternion_set_ = false;
  std::optional<Eigen::Isometry3d> matrix_;
  Eigen::Isometry3d transform_ = Eigen::Isometry3d::Identity();
  std::optional<std::string> frame_;
  NanPolicy nan_;
};

}  // namespace cellmap::filters
