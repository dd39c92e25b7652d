#pragma once
#include "cellmap/sdk.hpp"

namespace example {

// Reads the box zones of a zone file. Its `path` has the editor role of the zones file, so `cellmap serve`
// edits that file for this node as it does for the project's own zone reader (docs/plugins.md, "Editor roles").
class ZoneBoxesNode final : public cellmap::Node {
 public:
  static cellmap::NodeSpec spec();
  void params(cellmap::ParamBinder& b);
  void run(cellmap::Context& ctx) override;

 private:
  std::filesystem::path path_;
};

}  // namespace example
