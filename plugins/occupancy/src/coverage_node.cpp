#include "coverage_node.hpp"

#include <fmt/format.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

#include "cellmap/kit/robot_shapes.hpp"
#include "cellmap/phases.hpp"
#include "coverage_level.hpp"
#include "coverage_measure.hpp"

namespace cellmap::occupancy {

NodeSpec CoverageNode::spec() {
  return NodeSpec("occupancy.coverage", "What of the robot's reach the walk has not seen, and where to stand to see it")
      .describe(fmt::format(
          "Measures coverage without ground truth. The scans are ray-cast (OctoMap's sensor model, one update a "
          "cell a scan) into a grid of `leaf` cells about the robot's base that holds the reach and the places "
          "to look from; only rays passing within `reach` of the base are cast. The seen surface is the "
          "occupied cells within reach (with `occupancy` wired, its occupied voxels too: the user's added "
          "voxels); the unseen surface is the unknown cells within reach that share a face with a free cell: "
          "where the space the walk looked through ends without a surface. Cells inside the robot's shapes "
          "(with `robot` wired) count as neither. unseen_share = unseen / (seen + unseen); the cell is done under "
          "{:g}. The largest unseen patches (cells touching by a face, an edge or a corner) get a standpoint "
          "each: of places at the walk's own eye height (the median of the scans' origins) on rings 0.5 m apart "
          "about the patch, min_distance to max_distance from its centre, with nothing occupied from the floor "
          "(head_height below the eye) up to the eye, the one whose sight lines reach most of the patch through "
          "free cells or the patch's own (outside the reach, through any cell not seen occupied). A base mounted "
          "more than {:g} degrees off the map's up (hanging, on a wall; with `transform`) gets its grid turned "
          "level about its origin: a person stands on the floor whatever the robot hangs from. "
          "Metrics: unseen_share, unseen_cells, seen_cells, "
          "reachable_cells, free_cells (within reach), robot_cells, patches, largest_patch, standpoints, rays, "
          "points, grid_turn_deg.",
          kDoneShare, kLevelDeg))
      .input(kScans, "scans with sensor origins: in the robot base frame, or in the map frame with `transform`")
      .input(kTransform, "map -> robot base (robot.register's result), when the scans are in the map frame")
      .input(kOccupancy, "the workspace before padding, base frame: its occupied voxels are seen surface")
      .input(kRobot, "the posed robot, base frame: its own cells are neither seen nor unseen")
      .output(kUnseen, "the unseen surface cells' centres, base frame", Role::Unseen)
      .output(kStandpoints, "where to stand: the eye (points) and the way to look (normals), base frame, the largest "
                            "patch's first", Role::Standpoints)
      .metric_role(Role::UnseenShare, "unseen_share", kDoneShare)
      .metric_role(Role::UnseenCells, "unseen_cells")
      .metric_role(Role::ReachableCells, "reachable_cells");
}

void CoverageNode::params(ParamBinder& b) {
  b.real("reach", cast_.reach, 1.3).range(0.05, 50).with_unit("m")
      .describe("radius of the robot's reach about its base: the cells measured");
  b.real("leaf", leaf_, 0.1).range(0.01, 1).with_unit("m").describe("cell size of the coverage grid");
  b.integer("ray_step", cast_.ray_step, 1).range(1, 1000).describe("cast every n-th point of a scan");
  b.real("head_height", stand_.head_height, 1.6).range(0.3, 3).with_unit("m")
      .describe("a person's eye above the floor: the standpoints' eye is the walk's own median height and the "
                "floor they stand on this far below it");
  b.real("min_distance", stand_.min_distance, 1.0).range(0, 20).with_unit("m")
      .describe("a standpoint's eye at least this far from its patch's centre");
  b.real("max_distance", stand_.max_distance, 3.0).range(0.1, 20).with_unit("m")
      .describe("and at most this far")
      .check([this] { return stand_.min_distance < stand_.max_distance; }, "min_distance must be below max_distance");
  b.integer("standpoints", stand_.patches, 3).range(0, 50).describe("the largest this many unseen patches get a standpoint");
  b.integer("min_patch", stand_.min_patch, 4).range(1, 1000000).with_unit("cells")
      .describe("smaller unseen patches get no standpoint");
}

namespace {

// The occupied leaves of the workspace (base frame) as occupied cells (a leaf finer than a cell marks the cell
// holding it). In a turned grid a leaf's box is no longer the grid's: it marks the cells of points spread through
// it at most half a cell apart (a leaf finer than that, its centre's cell).
void mark_occupancy(CoverageGrid& g, const octomap::OcTree& tree, const Eigen::Matrix3d& turn, bool turned) {
  // Every cell of a turned grid lies within this of the base's origin along each of the base's axes.
  const Eigen::Vector3d far = g.lo() + g.leaf() * Eigen::Vector3d(g.dims()[0], g.dims()[1], g.dims()[2]);
  const double extent = std::sqrt(3.0) * std::max(g.lo().cwiseAbs().maxCoeff(), far.cwiseAbs().maxCoeff());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double h = it.getSize() / 2 - 1e-6;
    const octomap::point3d c = it.getCoordinate();
    if (turned) {
      // Only the part of the leaf within the grid's extent is sampled: a coarse pruned leaf costs what the grid
      // holds of it.
      Eigen::Vector3d lo(c.x() - h, c.y() - h, c.z() - h), hi(c.x() + h, c.y() + h, c.z() + h);
      lo = lo.cwiseMax(Eigen::Vector3d::Constant(-extent));
      hi = hi.cwiseMin(Eigen::Vector3d::Constant(extent));
      if ((hi.array() < lo.array()).any()) continue;
      const double step = g.leaf() / 2;
      int n[3];
      for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / step)));
      for (int i = 0; i < n[0]; ++i)
        for (int j = 0; j < n[1]; ++j)
          for (int k = 0; k < n[2]; ++k) {
            const Eigen::Vector3d p(lo.x() + (i + 0.5) * (hi.x() - lo.x()) / n[0], lo.y() + (j + 0.5) * (hi.y() - lo.y()) / n[1],
                                    lo.z() + (k + 0.5) * (hi.z() - lo.z()) / n[2]);
            int a[3];
            if (g.cell_of(turn * p, a)) g.set(g.index(a[0], a[1], a[2]), CoverageGrid::kOccupied);
          }
      continue;
    }
    int a[3], b[3];
    if (!g.cell_of({c.x() - h, c.y() - h, c.z() - h}, a) || !g.cell_of({c.x() + h, c.y() + h, c.z() + h}, b)) {
      if (!g.cell_of({c.x(), c.y(), c.z()}, a)) continue;
      std::copy(a, a + 3, b);
    }
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x) g.set(g.index(x, y, z), CoverageGrid::kOccupied);
  }
}

// Cells whose centre lies in the robot's shapes grown by half a cell's diagonal: cells the robot fills or meets.
// The shapes are in the base frame; `turn` takes it to the grid's.
std::size_t mark_robot(CoverageGrid& g, const RobotModel& robot, const Eigen::Matrix3d& turn) {
  const double pad = g.leaf() * std::sqrt(3.0) / 2;
  const auto shapes = kit::inflate_robot(robot, pad, 1.0);
  const Eigen::AlignedBox3d in_base = kit::robot_bounds(robot);
  if (in_base.isEmpty()) return 0;
  Eigen::AlignedBox3d box;
  for (int corner = 0; corner < 8; ++corner)
    box.extend(turn * in_base.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
  const Eigen::Matrix3d back = turn.transpose();
  int a[3], b[3];
  const Eigen::Vector3d lo = box.min().array() - pad, hi = box.max().array() + pad;
  for (int k = 0; k < 3; ++k) {
    a[k] = std::max(0, static_cast<int>(std::floor((lo[k] - g.lo()[k]) / g.leaf())));
    b[k] = std::min(g.dims()[k] - 1, static_cast<int>(std::floor((hi[k] - g.lo()[k]) / g.leaf())));
  }
  std::size_t cells = 0;
  for (int z = a[2]; z <= b[2]; ++z)
    for (int y = a[1]; y <= b[1]; ++y)
      for (int x = a[0]; x <= b[0]; ++x) {
        const Eigen::Vector3d p = back * g.centre(x, y, z);
        for (const auto& s : shapes)
          if (s.may_meet(p, 0) && s.contains(p)) {
            g.set(g.index(x, y, z), CoverageGrid::kRobot);
            ++cells;
            break;
          }
      }
  return cells;
}

}  // namespace

void CoverageNode::run(Context& ctx) {
  const auto scans = ctx.input(kScans);
  const auto transform = ctx.input(kTransform);
  const auto occupancy = ctx.input(kOccupancy);
  const auto robot = ctx.input(kRobot);
  if (scans->scans.empty()) throw Error("occupancy.coverage: scans: no scans to cast");
  Eigen::Isometry3d to_base = Eigen::Isometry3d::Identity();
  std::string base = scans->frame;
  if (transform) {
    if (transform->source_frame != scans->frame)
      throw Error(fmt::format("occupancy.coverage: the scans are in frame '{}', the transform maps '{}' to '{}'",
                              scans->frame, transform->source_frame, transform->target_frame));
    to_base = transform->transform;
    base = transform->target_frame;
  }
  if (robot && !robot->base_frame.empty() && robot->base_frame != base)
    throw Error(fmt::format("occupancy.coverage: the scans are in frame '{}', the robot's base is '{}'{}", base,
                            robot->base_frame, transform ? "" : ": wire the map -> base transform"));
  if (occupancy && occupancy->frame != base)
    throw Error(fmt::format("occupancy.coverage: the occupancy is in frame '{}', the scans in '{}'", occupancy->frame, base));

  const GridFrame frame = grid_frame(transform ? &to_base : nullptr, *scans, stand_.head_height);
  const bool turned = frame.turn_deg > 0;
  Eigen::Isometry3d to_grid = to_base;
  if (turned) to_grid.prerotate(frame.turn);
  // The reach, and around it the places a person looks from, down to the ground they stand on.
  const double wide = cast_.reach + stand_.max_distance;
  const double top = std::max(cast_.reach, frame.eye) + leaf_;
  // Down to the floor in whole cells below -reach, so that the cells are the same wherever the floor is.
  const double bottom = -cast_.reach - leaf_ * std::max(0.0, std::ceil((-cast_.reach - frame.floor) / leaf_));
  // Each thread keeps 8 bytes a cell: a grid is refused before it could take gigabytes.
  const double cells = std::ceil(2 * wide / leaf_) * std::ceil(2 * wide / leaf_) * std::ceil((top - bottom) / leaf_);
  if (cells > double(kMaxCells))
    throw Error(fmt::format("occupancy.coverage: reach {} m and max_distance {} m at leaf {} m make a grid of {:.0f} "
                            "cells, more than {}: raise leaf (the grid spans {:.2f} to {:.2f} m up and down about the "
                            "base: the reach, the walk's eye and the floor below it)",
                            cast_.reach, stand_.max_distance, leaf_, cells, kMaxCells, bottom, top));
  Phases phases;
  phases.begin("grid");
  CoverageGrid grid({-wide, -wide, bottom}, {wide, wide, top}, leaf_);
  CastOptions cast = cast_;
  cast.threads = ctx.threads();
  phases.begin("cast");
  const CastStats cs = cast_scans(grid, *scans, to_grid, cast, "occupancy.coverage: scans");
  phases.begin("marks");
  if (occupancy && occupancy->tree) mark_occupancy(grid, *occupancy->tree, frame.turn, turned);
  const std::size_t robot_cells = robot ? mark_robot(grid, *robot, frame.turn) : 0;

  phases.begin("measure");
  const Coverage cov = measure_coverage(grid, cast_.reach);
  const auto patches = unseen_patches(grid, cov.unseen);
  std::vector<std::uint8_t> unseen(grid.size(), 0);
  for (std::size_t c : cov.unseen) unseen[c] = 1;
  phases.begin("standpoints");
  StandpointOptions stand = stand_;
  stand.walked = cast_.reach + leaf_ * std::sqrt(3.0);  // as cast_scans walks them
  stand.eye = frame.eye;
  stand.floor = frame.floor;
  const auto stands = find_standpoints(grid, patches, unseen, stand);

  // Back in the base frame (a level grid is the base's own).
  const Eigen::Matrix3d back = frame.turn.transpose();
  const auto in_base = [&](const Eigen::Vector3d& v) -> Eigen::Vector3f {
    return turned ? Eigen::Vector3d(back * v).cast<float>() : v.cast<float>();
  };
  auto unseen_cloud = std::make_shared<PointCloud>();
  unseen_cloud->frame = base;
  for (std::size_t c : cov.unseen) unseen_cloud->points.push_back(in_base(grid.centre(c)));
  auto stand_cloud = std::make_shared<PointCloud>();
  stand_cloud->frame = base;
  for (const auto& s : stands) {
    stand_cloud->points.push_back(in_base(s.eye));
    stand_cloud->normals.push_back(in_base(s.look));
  }
  phases.report(ctx);
  ctx.metric("unseen_share", cov.share());
  ctx.metric("unseen_cells", static_cast<std::int64_t>(cov.unseen.size()));
  ctx.metric("seen_cells", static_cast<std::int64_t>(cov.seen));
  ctx.metric("reachable_cells", static_cast<std::int64_t>(cov.seen + cov.unseen.size()));
  ctx.metric("free_cells", static_cast<std::int64_t>(cov.free));
  ctx.metric("robot_cells", static_cast<std::int64_t>(robot_cells));
  ctx.metric("patches", static_cast<std::int64_t>(patches.size()));
  ctx.metric("largest_patch", static_cast<std::int64_t>(patches.empty() ? 0 : patches.front().size()));
  ctx.metric("standpoints", static_cast<std::int64_t>(stands.size()));
  ctx.metric("rays", static_cast<std::int64_t>(cs.rays));
  ctx.metric("points", static_cast<std::int64_t>(cs.points));
  ctx.metric("grid_turn_deg", frame.turn_deg);
  ctx.output(kUnseen, std::move(unseen_cloud));
  ctx.output(kStandpoints, std::move(stand_cloud));
}

}  // namespace cellmap::occupancy
