#pragma once
#include "cellmap/sdk.hpp"
#include "report.hpp"

namespace cellmap::eval {

// Reads finished runs' reports and writes a Markdown report with SVG pictures beside it.
class ReportNode final : public Node {
 public:
  static NodeSpec spec();
  void params(ParamBinder& b);
  void run(Context& ctx) override;

 private:
  std::map<std::string, std::string> runs_;
  std::filesystem::path out_;
  ReportNames names_;
};

}  // namespace cellmap::eval
