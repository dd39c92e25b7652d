#include "cloud_checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cellmap/kit/keep_points.hpp"

namespace cellmap::filters {

ParamBinding& nan_param(ParamBinder& b, NanPolicy& policy) {
  return b.choice("nan", policy, "reject", {{"reject", NanPolicy::Reject}, {"drop", NanPolicy::Drop}})
      .describe("What a point with a NaN or infinite coordinate does: reject (the run fails naming the point) "
                "or drop (the point is removed and counted in the nan_dropped metric).");
}

static bool finite(const Eigen::Vector3f& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

void require_points(const PointCloud& c, const std::string& what) {
  if (c.empty()) throw Error(what + " is empty");
  // The sorts and grids pack a point's index in 32 bits; past that they would silently mix points up.
  if (c.size() > 0xffffffffull)
    throw Error(what + " holds " + std::to_string(c.size()) + " points: the filters index at most 4294967295");
}

std::shared_ptr<const PointCloud> usable_cloud(const std::shared_ptr<const PointCloud>& in, const std::string& port,
                                               NanPolicy policy, std::size_t* dropped) {
  const std::string what = "input '" + port + "'";
  if (!in) throw Error(what + " is not wired");
  in->check_consistent(what);
  require_points(*in, what);
  std::size_t first_bad = in->size();
  for (std::size_t i = 0; i < in->size(); ++i)
    if (!finite(in->points[i])) { first_bad = i; break; }
  if (dropped) *dropped = 0;
  if (first_bad == in->size()) return in;
  if (policy == NanPolicy::Reject) {
    const auto& p = in->points[first_bad];
    throw Error(fmt::format("{}: point {} is not finite ({} {} {}); set nan: drop to remove such points", what,
                            first_bad, p.x(), p.y(), p.z()));
  }
  std::vector<std::uint8_t> keep(in->size());
  for (std::size_t i = 0; i < in->size(); ++i) keep[i] = finite(in->points[i]);
  auto out = std::make_shared<PointCloud>(kit::keep_points(*in, keep));
  if (dropped) *dropped = in->size() - out->size();
  if (out->empty()) throw Error(fmt::format("{}: none of its {} points is finite", what, in->size()));
  return out;
}

}  // namespace cellmap::filters
