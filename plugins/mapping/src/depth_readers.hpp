#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "cellmap/sdk.hpp"
#include "depth_folder_reader.hpp"
#include "depth_fusion.hpp"
#include "hl2ss_reader.hpp"
#include "mesh_sampling.hpp"
#include "stream_recorder.hpp"
#include "tum_reader.hpp"

namespace cellmap::mapping {

class MeshSamplerNode final : public Node {
 public:
  static NodeSpec spec();
  explicit MeshSamplerNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::optional<std::size_t> count_;
  double density_ = 0;
  SampleOptions options_;
};

class ReadStreamRecorderNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadStreamRecorderNode(const Params& p);
  void run(Context& ctx) override;

 private:
  StreamRecorderOptions options_;
};

class ReadHl2ssNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadHl2ssNode(const Params& p);
  void run(Context& ctx) override;

 private:
  Hl2ssOptions options_;
};

class ReadTumNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadTumNode(const Params& p);
  void run(Context& ctx) override;

 private:
  TumOptions options_;
};

class ReadDepthFolderNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadDepthFolderNode(const Params& p);
  void run(Context& ctx) override;

 private:
  DepthFolderOptions options_;
};

class DepthFuserNode final : public Node {
 public:
  static NodeSpec spec();
  explicit DepthFuserNode(const Params& p);
  void run(Context& ctx) override;

 private:
  FusionOptions options_;
};

// Figures every depth reader reports.
void report_sequence(Context& ctx, const DepthSequence& seq);
// fx, fy, cx, cy of the readers that take a pinhole camera as parameters, declared and read in one place.
NodeSpec& add_pinhole_params(NodeSpec& spec);
Pinhole read_pinhole_params(const Params& p);

}  // namespace cellmap::mapping
