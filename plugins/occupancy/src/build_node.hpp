#pragma once
// The occupancy plugin's nodes; each is defined in its own file, the logic they call lives beside them.
#include <set>
#include <string>

#include "cellmap/sdk.hpp"
#include "tree_ops.hpp"

namespace cellmap::occupancy {

class BuildNode final : public Node {
 public:
  static NodeSpec spec();
  explicit BuildNode(const Params& p);
  void run(Context& ctx) override;

 private:
  bool raycast_ = false;
  double leaf_ = 0.05;
  SensorModel model_;
  double max_range_ = -1.0;
  double keep_radius_ = 0;
  std::string frame_;
};

class PadNode final : public Node {
 public:
  static NodeSpec spec();
  explicit PadNode(const Params& p);
  void run(Context& ctx) override;

 private:
  int levels_ = 1;
};

class ReadEditsNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadEditsNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

class WriteEditsNode final : public Node {
 public:
  static NodeSpec spec();
  explicit WriteEditsNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

class EditNode final : public Node {
 public:
  static NodeSpec spec();
  explicit EditNode(const Params& p);
  void run(Context& ctx) override;

 private:
  bool strict_ = true;
};

class ApplyZonesNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ApplyZonesNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::set<Zone::Kind> kinds_;
};

// Publishes a tree with the figures every node that makes a map reports.
void publish_map(Context& ctx, std::shared_ptr<const octomap::OcTree> tree, const std::string& frame);

}  // namespace cellmap::occupancy
