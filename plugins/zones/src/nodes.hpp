#pragma once
#include <string>

#include "cellmap/sdk.hpp"
#include "moveit_scene.hpp"

namespace cellmap::zones {

class ReadNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ReadNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

class WriteNode final : public Node {
 public:
  static NodeSpec spec();
  explicit WriteNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string path_;
};

class ExportMoveitNode final : public Node {
 public:
  static NodeSpec spec();
  explicit ExportMoveitNode(const Params& p);
  void run(Context& ctx) override;

 private:
  std::string scene_path_, controller_path_, scene_name_, frame_;
  ExportOptions opt_;
};

// Writes text to the staged file for `path`.
void write_staged(Context& ctx, const std::string& path, const std::string& text);

}  // namespace cellmap::zones
