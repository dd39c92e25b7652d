#pragma once
#include <memory>
#include <vector>

#include "cellmap/sdk.hpp"
#include "cloud_checks.hpp"

namespace cellmap::filters {

// Concatenation in order. Normals (colours) are kept only when every part has them. All parts must share a
// frame: merging clouds of different frames is a wiring mistake, so it throws naming the first mismatch.
PointCloud merge_clouds(const std::vector<std::shared_ptr<const PointCloud>>& parts);

class MergeNode final : public Node {
 public:
  static NodeSpec spec();
  explicit MergeNode(const Params& p);
  void run(Context& ctx) override;

 private:
  NanPolicy nan_;
};

}  // namespace cellmap::filters
