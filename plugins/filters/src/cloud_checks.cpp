#include "cloud_checks.hpp"

#include <cmath>

#include <fmt/format.h>

#include "cellmap/kit/huge_pages.hpp"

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
  auto out = std::make_shared<PointCloud>(select_mask(*in, keep));
  if (dropped) *dropped = in->size() - out->size();
  if (out->empty()) throw Error(fmt::format("{}: none of its {} points is finite", what, in->size()));
  return out;
}

PointCloud select_points(const PointCloud& in, const std::vector<std::uint32_t>& idx) {
  // Written into huge pages: a kept cloud is fresh memory, and on 4 KB pages its page faults cost more than the
  // copy (crop of the demo's 731k-point map: 17 ms).
  PointCloud out;
  out.frame = in.frame;
  const auto gather = [&idx](const auto& from, auto& to) {
    kit::resize_huge(to, idx.size());
    for (std::size_t k = 0; k < idx.size(); ++k) to[k] = from[idx[k]];
  };
  gather(in.points, out.points);
  if (in.has_normals()) gather(in.normals, out.normals);
  if (in.has_colors()) gather(in.colors, out.colors);
  return out;
}

PointCloud select_mask(const PointCloud& in, const std::vector<std::uint8_t>& keep) {
  std::vector<std::uint32_t> idx;
  idx.reserve(in.size());
  for (std::size_t i = 0; i < keep.size(); ++i)
    if (keep[i]) idx.push_back(static_cast<std::uint32_t>(i));
  return select_points(in, idx);
}

}  // namespace cellmap::filters
