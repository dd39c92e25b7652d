#include "map_agreement.hpp"

#include <fmt/format.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

namespace cellmap::eval {

namespace {

// A finest-level key packed into one integer, each axis shifted by kPad into 17 bits, so a neighbour's key within
// kPad voxels is the packed key plus a packed offset: no wrap at the tree's edge, no carry between axes.
constexpr std::int64_t kPad = 8;
constexpr int kBits = 17;

std::int64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
  return ((x + kPad) << (2 * kBits)) | ((y + kPad) << kBits) | (z + kPad);
}

// More voxels than this (about 1.3 GB of hash set) and a map is not one a robot cell makes: a coarse occupied
// leaf near the root of a broken file, refused before the set is filled.
constexpr std::size_t kMaxVoxels = std::size_t{1} << 25;

using VoxelSet = std::unordered_set<std::int64_t>;

const octomap::OcTree& tree_of(const OccupancyMap& m, const char* port) {
  if (!m.tree) throw Error(std::string("eval.map_agreement: input '") + port + "' holds no tree");
  return *m.tree;
}

// The occupied voxels at the finest resolution: a leaf at depth d covers 2^(16-d) finest keys per axis from its
// index (low-corner) key.
VoxelSet occupied_voxels(const octomap::OcTree& tree, const char* port) {
  const unsigned depth = tree.getTreeDepth();
  std::size_t count = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it)) {
      const std::size_t side = std::size_t{1} << (depth - it.getDepth());
      count += side * side * side;
      if (count > kMaxVoxels)
        throw Error(std::string("eval.map_agreement: input '") + port + "' holds more than " +
                    std::to_string(kMaxVoxels) + " occupied voxels at its finest resolution");
    }
  if (count == 0)
    throw Error(std::string("eval.map_agreement: input '") + port +
                "' holds no occupied voxel: no share of it can agree or disagree");
  VoxelSet voxels;
  voxels.reserve(count);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const int side = 1 << (depth - it.getDepth());
    const octomap::OcTreeKey low = it.getIndexKey();
    for (int i = 0; i < side; ++i)
      for (int j = 0; j < side; ++j)
        for (int k = 0; k < side; ++k) voxels.insert(pack(low[0] + i, low[1] + j, low[2] + k));
  }
  return voxels;
}

// Packed offsets of the (2t+1)^3 neighbours, the nearest first, so an agreeing voxel is mostly found at once.
std::vector<std::int64_t> neighbour_offsets(int tolerance) {
  std::vector<std::array<int, 3>> d;
  for (int x = -tolerance; x <= tolerance; ++x)
    for (int y = -tolerance; y <= tolerance; ++y)
      for (int z = -tolerance; z <= tolerance; ++z) d.push_back({x, y, z});
  std::stable_sort(d.begin(), d.end(), [](const auto& a, const auto& b) {
    return a[0] * a[0] + a[1] * a[1] + a[2] * a[2] < b[0] * b[0] + b[1] * b[1] + b[2] * b[2];
  });
  std::vector<std::int64_t> out;
  for (const auto& o : d) out.push_back(pack(o[0], o[1], o[2]) - pack(0, 0, 0));
  return out;
}

// How many voxels of `from` have a voxel of `to` at one of `offsets`.
std::size_t agreeing(const VoxelSet& from, const VoxelSet& to, const std::vector<std::int64_t>& offsets, int threads) {
  const std::vector<std::int64_t> keys(from.begin(), from.end());
  std::size_t count = 0;
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(static, 4096) reduction(+ : count)
  for (long v = 0; v < static_cast<long>(keys.size()); ++v)
    for (const std::int64_t o : offsets)
      if (to.count(keys[v] + o)) {
        ++count;
        break;
      }
  return count;
}

}  // namespace

MapAgreement compare_maps(const OccupancyMap& map, const OccupancyMap& reference, int tolerance, int threads) {
  if (tolerance < 0 || tolerance > kPad)
    throw Error(fmt::format("eval.map_agreement: tolerance {} is outside 0..{} voxels", tolerance, kPad));
  const octomap::OcTree& a = tree_of(map, "map");
  const octomap::OcTree& b = tree_of(reference, "reference");
  if (map.frame != reference.frame)
    throw Error("eval.map_agreement: map is in frame '" + map.frame + "', reference in '" + reference.frame +
                "': compare maps of the same frame");
  // The same grid: OcTree keys count voxels from the same origin, so equal resolutions mean equal keys.
  if (std::abs(a.getResolution() - b.getResolution()) > 1e-9 * b.getResolution())
    throw Error(fmt::format("eval.map_agreement: map's finest resolution is {} m, reference's {} m: compare maps "
                            "of the same resolution", a.getResolution(), b.getResolution()));
  const VoxelSet va = occupied_voxels(a, "map");
  const VoxelSet vb = occupied_voxels(b, "reference");
  MapAgreement r;
  r.resolution = a.getResolution();
  r.map_voxels = va.size();
  r.reference_voxels = vb.size();
  const auto same = neighbour_offsets(0);
  r.equal_voxels = va.size() <= vb.size() ? agreeing(va, vb, same, threads) : agreeing(vb, va, same, threads);
  const auto near = neighbour_offsets(tolerance);
  r.map_agreeing = tolerance == 0 ? r.equal_voxels : agreeing(va, vb, near, threads);
  r.reference_agreeing = tolerance == 0 ? r.equal_voxels : agreeing(vb, va, near, threads);
  return r;
}

NodeSpec MapAgreementNode::spec() {
  NodeSpec s("eval.map_agreement", "How far one occupancy map equals another of the same frame, voxel by voxel");
  s.describe(
       "Compares the occupied voxels of `map` and `reference` at their finest resolution (a coarse occupied leaf, "
       "as pruning or occupancy.pad leaves, stands for every finest voxel it covers): a voxel of one agrees when "
       "the other holds an occupied voxel within `tolerance` voxels on each axis. Gives the share of each map's "
       "voxels that agree with the other, the same at tolerance 0 (exactly equal), and the voxels that disagree. "
       "Made to compare a live run's final map with the batch map of the same frames. The two must be in the same "
       "frame and at the same finest resolution; an empty map is an error (a share of nothing is no figure).")
      .input(kMap, "the map compared (e.g. the live run's workspace)")
      .input(kReference, "the reference map (e.g. the batch run's workspace of the same frames)")
      .output(kMetrics, "the counts and shares, for a report node");
  return s;
}

void MapAgreementNode::params(ParamBinder& b) {
  b.integer("tolerance", tolerance_, 1).range(0, 5).with_unit("voxels")
      .describe("how many finest voxels apart on each axis (Chebyshev) two occupied voxels still agree; 0: the same voxel");
}

void MapAgreementNode::run(Context& ctx) {
  const MapAgreement r = compare_maps(*ctx.input(kMap), *ctx.input(kReference), tolerance_, ctx.threads());
  auto report = std::make_shared<MetricReport>();
  auto put = [&](const std::string& name, MetricValue v) {
    ctx.metric(name, v);
    report->values.emplace_back(name, std::move(v));
  };
  auto count = [&](const std::string& name, std::size_t v) { put(name, MetricValue(static_cast<std::int64_t>(v))); };
  auto share = [&](const std::string& name, std::size_t part, std::size_t whole) {
    put(name, MetricValue(static_cast<double>(part) / static_cast<double>(whole)));
  };
  count("map_voxels", r.map_voxels);
  count("reference_voxels", r.reference_voxels);
  share("map_agreeing_share", r.map_agreeing, r.map_voxels);
  share("reference_agreeing_share", r.reference_agreeing, r.reference_voxels);
  share("map_equal_share", r.equal_voxels, r.map_voxels);
  share("reference_equal_share", r.equal_voxels, r.reference_voxels);
  count("map_disagreeing", r.map_voxels - r.map_agreeing);
  count("reference_disagreeing", r.reference_voxels - r.reference_agreeing);
  count("equal_voxels", r.equal_voxels);
  put("resolution", MetricValue(r.resolution));
  ctx.output(kMetrics, report);
}

}  // namespace cellmap::eval
