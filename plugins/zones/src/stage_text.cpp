#include "stage_text.hpp"

#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::zones {

void write_staged(Context& ctx, const std::string& path, const std::string& text) {
  const auto tmp = ctx.stage_file(path);
  std::ofstream f(tmp);
  if (!f) throw Error(path + ": cannot open for writing");
  f << text;
  if (!f.flush()) throw Error(path + ": write failed");
}

}  // namespace cellmap::zones
