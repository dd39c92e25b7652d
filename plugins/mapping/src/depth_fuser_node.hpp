#pragma once
#include <chrono>
#include <mutex>

#include "cellmap/sdk.hpp"
#include "depth_fusion.hpp"
#include "joint_align.hpp"
#include "scan_views.hpp"
#include "voxel_means.hpp"

namespace cellmap::mapping {

class DepthFuserNode final : public FrameNode {
 public:
  static constexpr Input<DepthSequence> kDepth{"depth"};
  static constexpr Output<PointCloud> kCloud{"cloud"};
  static constexpr Output<ScanSet> kScans{"scans"};

  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;
  // A live run (depth_fuser_live.cpp): each new frame is fused as it comes with the bias known so far.
  void begin(Context& ctx) override;
  void add(Context& ctx) override;
  void snapshot(Context& ctx, bool last) override;

 private:
  // What one batch fusion used and gave: run() publishes it, a live snapshot that recalibrates starts from it.
  struct Fused {
    std::shared_ptr<const DepthSequence> seq;  // after frame_step and the levelled poses
    FusionOptions options;                     // with the bias the fusion took off
    FusionResult result;
    FloorLevel level;                          // how the fit levelled the frames, for the frames after them
    std::size_t frames_in = 0;                 // before frame_step
    double disagreement = -1, noise = -1, range_share = -1;  // the aligned frames' (ScanSet's); -1: not aligned
    std::chrono::steady_clock::time_point start;
  };
  // A whole walk: the bias (estimated or given) and the levelled frames (prepare), then their fusion (fuse). With
  // `into` (options_.voxel) the frames' reduction also goes there, and with `views` (scan_view_cell) the views
  // their scans took, for a live run to go on adding to.
  Fused prepare(Context& ctx, std::shared_ptr<const DepthSequence> seq);
  void fuse(Context& ctx, Fused& f, VoxelMeans* into = nullptr, ScanViews* views = nullptr);
  void publish(Context& ctx, const Fused& f);
  // Every frame_step-th of frames [from, end) of `seq`, a view that loads from seq's own source.
  std::shared_ptr<const DepthSequence> every_step(const std::shared_ptr<const DepthSequence>& seq, std::size_t from) const;
  enum class Calibrate { Off, Floor, Auto };
  // The calibration's field, or none with why, as `auto` goes on without it; the bias to take off per pixel.
  std::vector<float> calibrate(Context& ctx, std::shared_ptr<const DepthSequence>& seq, FloorLevel& level);
  FloorCalibrationOptions floor_options() const;
  // align: joint: the frames' poses adjusted together (joint_align.hpp), reported; `seq` then holds them.
  // Sets f.disagreement, the aligned frames' disagreement beyond their noise, f.noise and f.range_share (ScanSet's).
  void align(Context& ctx, Fused& f, std::shared_ptr<const DepthSequence>& seq);
  // ICP and the joint alignment of every frame move each frame's pose by what the whole walk shows: a live run
  // cannot fuse a frame as it comes and keep it, so every snapshot fuses the walk so far again.
  bool whole_walk() const { return options_.icp || (align_ == Align::Joint && align_options_.frames == 0); }
  // What a live run estimates from the walk so far and fuses the frames after it with: the floor's field and
  // levelling, and the joint alignment of at most align_frames frames (its field; the frames it aligned are in
  // the refit's own fusion). Refitted on a schedule, as the walk grows.
  bool refitting() const {
    return calibrate_ != Calibrate::Off || (align_ == Align::Joint && align_options_.frames > 0);
  }
  void report_field(Context& ctx, const DepthSequence& seq, const BiasField& field);

  FusionOptions options_;
  RangeBias given_;
  int frame_step_ = 1;
  int final_refit_ = 300;  // frames: a live walk up to this long ends with the batch fusion
  Calibrate calibrate_ = Calibrate::Off;
  enum class Align { None, Joint };
  Align align_ = Align::None;
  JointAlignOptions align_options_;
  bool level_poses_ = true, offset_set_ = false, edge_set_ = false;
  Eigen::Vector3d up_{0, 1, 0};

  struct Live {
    std::shared_ptr<PointCloud> points;  // the scans' points; without `voxel`, also the fused cloud
    std::shared_ptr<ScanSet> scans;
    std::shared_ptr<VoxelMeans> means;   // with `voxel`: the fused cloud, as sums
    std::shared_ptr<ScanViews> views;    // with `scan_view_cell`: the views the scans so far took
    std::size_t frames_in = 0;       // input frames looked at
    std::size_t frames = 0;          // of them, fused (every frame_step-th)
    std::size_t pixels = 0;
    std::size_t calibrated_at = 0;   // frames fused when the bias was last estimated; 0: never
    std::string calibration;         // what the bias in use is, for the report
    std::vector<float> bias;         // per pixel, the bias the new frames are fused with
    RangeTable range_table;          // and the range's, when the alignment took one off
    FloorLevel level;                // with level_poses: how the new frames' poses are levelled
    std::size_t levelled = 0;        // frames fused after a fit whose pose was levelled
    std::shared_ptr<const DepthSequence> seq;  // the input as add() last took it in
  } live_;
  std::mutex live_mu_;  // live_: add() on the frame thread, snapshot() on the pass's
  // A snapshot that fits the floor again (or the batch fusion at the end); false when the live state stands.
  bool refit_snapshot(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, bool last);
  // Fuses frames [from, end) of seq with the live bias and appends them; under live_mu_. The delta it appended.
  FusionResult append(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, std::size_t from);
  // append() of frames [from, end) a few at a time, their delta dropped: the frames a refit was not fused with, so
  // that memory holds a few frames' pixels however many came while it ran.
  void catch_up(Context& ctx, const std::shared_ptr<const DepthSequence>& seq, std::size_t from);
};

}  // namespace cellmap::mapping
