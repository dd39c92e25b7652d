#include "scene.hpp"

#include "robot_mesh.hpp"

#include <octomap/OcTree.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <climits>
#include <cmath>
#include <cstring>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/occupancy.hpp"
#include "cellmap/types/robot.hpp"
#include "cellmap/types/transform.hpp"

namespace cellmap::serve {

using json = nlohmann::ordered_json;

void Capture::add(const engine::NodeView& v) {
  std::lock_guard<std::mutex> lock(mu_);
  for (const auto& [port, value] : v.outputs) values[v.id + "." + port] = value;
  Node n;
  n.type = v.type;
  n.cached = v.cached;
  for (const auto& [port, sources] : v.inputs) n.inputs[port] = sources;
  for (const auto& [k, m] : v.metrics) n.metrics[k] = std::visit([](const auto& x) { return json(x); }, m);
  nodes[v.id] = std::move(n);
}

DataPtr Capture::input(const std::string& node, const std::string& port) const {
  auto n = nodes.find(node);
  if (n == nodes.end()) return nullptr;
  auto p = n->second.inputs.find(port);
  if (p == n->second.inputs.end() || p->second.empty()) return nullptr;
  auto v = values.find(p->second.front());
  return v == values.end() ? nullptr : v->second;
}

namespace {

std::atomic<std::uint64_t> g_version{1};

template <class T>
std::shared_ptr<const T> as(const DataPtr& d) {
  return d && d->type_name() == T::kType ? std::static_pointer_cast<const T>(d) : nullptr;
}

void put(std::string& out, float f) { out.append(reinterpret_cast<const char*>(&f), sizeof f); }

// The stride that keeps at most max_points of n rows.
std::size_t stride_for(std::size_t n, std::size_t max_points) {
  return std::max<std::size_t>(1, (n + max_points - 1) / std::max<std::size_t>(1, max_points));
}

std::shared_ptr<Buffer> cloud_buffer(const PointCloud& c, const Eigen::Isometry3d& to_base, std::size_t max_points) {
  auto b = std::make_shared<Buffer>();
  const std::size_t step = stride_for(c.size(), max_points);
  b->bytes.reserve(c.size() / step * 12 + 12);
  const Eigen::Isometry3f t = to_base.cast<float>();
  for (std::size_t i = 0; i < c.size(); i += step) {
    const Eigen::Vector3f p = t * c.points[i];
    put(b->bytes, p.x());
    put(b->bytes, p.y());
    put(b->bytes, p.z());
    ++b->count;
  }
  b->total = c.size();
  return b;
}

// The colours of the points cloud_buffer keeps (the same stride), one float a point holding 0xRRGGBB (exact: 24
// bits), for the page's "source" colour mode.
std::shared_ptr<Buffer> colour_buffer(const PointCloud& c, std::size_t max_points) {
  auto b = std::make_shared<Buffer>();
  b->stride = 1;
  const std::size_t step = stride_for(c.size(), max_points);
  for (std::size_t i = 0; i < c.size(); i += step) {
    put(b->bytes, static_cast<float>(c.colors[i] & 0xffffffu));
    ++b->count;
  }
  b->total = c.size();
  return b;
}

// Whether every leaf under `n` is occupied: a face against such a region cannot be seen.
bool solid(const octomap::OcTree& t, const octomap::OcTreeNode* n) {
  if (!t.nodeHasChildren(n)) return t.isNodeOccupied(n);
  for (unsigned i = 0; i < 8; ++i)
    if (!t.nodeChildExists(n, i) || !solid(t, t.getNodeChild(n, i))) return false;
  return true;
}

// The tree's leaves on a dense grid of cells of `res` over their bounding box: each cell unknown, free (every
// leaf in it free) or occupied (any part occupied). A cell lookup is one array read where a tree search walks
// 16 levels: the face masks of the demo cell's 34 000 leaves took 37 ms by search.
class Grid {
 public:
  enum : std::uint8_t { kUnknown, kFree, kOccupied };
  double res = 0;
  long lo[3] = {0, 0, 0};
  long n[3] = {0, 0, 0};

  // False (and no grid) when the tree is empty or the box holds more than max_cells cells.
  bool make(const octomap::OcTree& tree, double cell_size, std::size_t max_cells) {
    res = cell_size;
    long hi[3] = {LONG_MIN, LONG_MIN, LONG_MIN};
    lo[0] = lo[1] = lo[2] = LONG_MAX;
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      long a[3], b[3];
      range(it, a, b);
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], a[k]), hi[k] = std::max(hi[k], b[k]);
    }
    if (lo[0] > hi[0]) return false;
    for (int k = 0; k < 3; ++k) n[k] = hi[k] - lo[k] + 1;
    if (double(n[0]) * double(n[1]) * double(n[2]) > double(max_cells)) return false;
    state_.assign(std::size_t(n[0] * n[1] * n[2]), kUnknown);
    for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
      long a[3], b[3];
      range(it, a, b);
      const std::uint8_t s = tree.isNodeOccupied(*it) ? kOccupied : kFree;
      for (long z = a[2]; z <= b[2]; ++z)
        for (long y = a[1]; y <= b[1]; ++y)
          for (long x = a[0]; x <= b[0]; ++x) {
            auto& v = state_[index(x, y, z)];
            v = std::max(v, s);
          }
    }
    return true;
  }

  // The cells a leaf covers, [a, b] on each axis (a leaf smaller than a cell: the cell holding it).
  void range(const octomap::OcTree::leaf_iterator& it, long a[3], long b[3]) const {
    const double h = it.getSize() / 2;
    const octomap::point3d c = it.getCoordinate();
    for (int k = 0; k < 3; ++k) {  // a quarter cell inwards of the leaf's faces keeps rounding off the edges
      a[k] = static_cast<long>(std::floor((c(k) - h) / res + 0.25));
      b[k] = static_cast<long>(std::floor((c(k) + h) / res - 0.25));
    }
  }
  std::uint8_t at(long x, long y, long z) const {
    if (x < lo[0] || y < lo[1] || z < lo[2] || x >= lo[0] + n[0] || y >= lo[1] + n[1] || z >= lo[2] + n[2])
      return kUnknown;
    return state_[index(x, y, z)];
  }
  float centre(long c) const { return static_cast<float>((double(c) + 0.5) * res); }

 private:
  std::size_t index(long x, long y, long z) const {
    return (std::size_t(z - lo[2]) * std::size_t(n[1]) + std::size_t(y - lo[1])) * std::size_t(n[0]) + std::size_t(x - lo[0]);
  }
  std::vector<std::uint8_t> state_;
};

static const int kFaces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

// The faces of a leaf covering cells [a, b] (on the grid at the tree's resolution, where every leaf covers
// whole cells) whose neighbour of the same size is not all occupied. The same size, not just the cells
// against the face: with the padding hidden, a voxel's face against its padding must still show.
int visible_faces(const Grid& g, const long a[3], const long b[3]) {
  int mask = 0;
  const long m = b[0] - a[0] + 1;
  for (int k = 0; k < 6; ++k) {
    long from[3] = {a[0], a[1], a[2]}, to[3] = {b[0], b[1], b[2]};
    const int axis = k / 2;
    const long shift = kFaces[k][axis] * m;
    from[axis] += shift;
    to[axis] += shift;
    bool all = true;
    for (long z = from[2]; z <= to[2] && all; ++z)
      for (long y = from[1]; y <= to[1] && all; ++y)
        for (long x = from[0]; x <= to[0] && all; ++x) all = g.at(x, y, z) == Grid::kOccupied;
    if (!all) mask |= 1 << k;
  }
  return mask;
}

// Occupied leaves as x y z size and a mask of the faces that can be seen (bit k: kFaces[k]), the larger leaves
// first (the page shows the map's own voxels, then each padding level, so hiding the padding is a shorter
// count). A face against an all-occupied region is hidden; a leaf with none to show is left out. The page
// draws only the faces: a software renderer's (CI's SwiftShader) time goes by the vertex. A map whose box is
// too large for a grid at its resolution is searched in the tree instead.
std::shared_ptr<Buffer> voxel_buffer(const octomap::OcTree& tree) {
  constexpr std::size_t kMaxGridCells = 64'000'000;
  struct Row {
    float x, y, z, size, faces;
  };
  std::vector<Row> rows;
  std::size_t total = 0;
  Grid grid;
  const bool dense = grid.make(tree, tree.getResolution(), kMaxGridCells);
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    ++total;
    const double size = it.getSize();
    const octomap::point3d c = it.getCoordinate();
    int mask = 0;
    if (dense) {
      long a[3], b[3];
      grid.range(it, a, b);
      mask = visible_faces(grid, a, b);
    } else {
      for (int k = 0; k < 6; ++k) {
        const auto& f = kFaces[k];
        octomap::OcTreeKey key;
        const octomap::point3d n = c + octomap::point3d(f[0], f[1], f[2]) * static_cast<float>(size);
        // search() gives the node at this depth or the leaf above it, null when that space is unknown.
        const auto* node = tree.coordToKeyChecked(n, it.getDepth(), key) ? tree.search(key, it.getDepth()) : nullptr;
        if (!node || !solid(tree, node)) mask |= 1 << k;
      }
    }
    if (mask) rows.push_back({c.x(), c.y(), c.z(), static_cast<float>(size), static_cast<float>(mask)});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.size > b.size; });
  auto b = std::make_shared<Buffer>();
  b->stride = 5;
  b->bytes.reserve(rows.size() * sizeof(Row));
  for (const auto& r : rows)
    for (float f : {r.x, r.y, r.z, r.size, r.faces}) put(b->bytes, f);
  b->count = rows.size();
  b->total = total;
  return b;
}

// Free and unknown space on the grid of the map before padding (cells of `leaf`): a cell is free when every
// leaf in it is free, occupied when any part is occupied, unknown when no leaf covers it. Unknown cells are
// counted inside the map's bounds: the box of its known cells and the ball about the base frame's origin that
// holds them all (a ray-cast map kept to the robot's reach is that ball). Rows are x y z of cell centres,
// decimated by a stride to at most `max_points` each. A box of more than 16M cells gives neither.
struct Space {
  std::shared_ptr<Buffer> free, unknown;
};

Space space_buffers(const octomap::OcTree& tree, double leaf, std::size_t max_points) {
  Space out{std::make_shared<Buffer>(), std::make_shared<Buffer>()};
  Grid g;
  if (!g.make(tree, leaf, 16'000'000)) return out;
  double reach2 = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const octomap::point3d c = it.getCoordinate();
    reach2 = std::max(reach2, double(c.x()) * c.x() + double(c.y()) * c.y() + double(c.z()) * c.z());
  }
  std::vector<float> free, unknown;
  for (long z = g.lo[2]; z < g.lo[2] + g.n[2]; ++z)
    for (long y = g.lo[1]; y < g.lo[1] + g.n[1]; ++y)
      for (long x = g.lo[0]; x < g.lo[0] + g.n[0]; ++x) {
        const std::uint8_t v = g.at(x, y, z);
        if (v == Grid::kOccupied) continue;
        const float p[3] = {g.centre(x), g.centre(y), g.centre(z)};
        if (v == Grid::kUnknown && double(p[0]) * p[0] + double(p[1]) * p[1] + double(p[2]) * p[2] > reach2) continue;
        auto& dst = v == Grid::kFree ? free : unknown;
        dst.insert(dst.end(), p, p + 3);
      }
  for (auto [rows, b] : {std::pair{&free, out.free.get()}, std::pair{&unknown, out.unknown.get()}}) {
    const std::size_t count = rows->size() / 3;
    const std::size_t step = stride_for(count, max_points);
    b->total = count;
    for (std::size_t i = 0; i < count; i += step) {
      b->bytes.append(reinterpret_cast<const char*>(rows->data() + i * 3), 12);
      ++b->count;
    }
  }
  return out;
}

// The robot's surface, one triangle a row (x y z of its three corners, base frame).
std::shared_ptr<Buffer> triangle_buffer(const RobotModel& robot, std::size_t max_triangles) {
  auto b = std::make_shared<Buffer>();
  b->stride = 9;
  const auto tris = robot_triangles(robot, max_triangles);
  b->bytes.reserve(tris.size() * 36);
  for (const auto& t : tris)
    for (const auto& v : t)
      for (int k = 0; k < 3; ++k) put(b->bytes, v[k]);
  b->count = tris.size();
  b->total = tris.size();
  return b;
}

json matrix_json(const Eigen::Isometry3d& t) {
  json m = json::array();
  for (int c = 0; c < 4; ++c)  // column-major, as three.js Matrix4.fromArray reads it
    for (int r = 0; r < 4; ++r) m.push_back(t.matrix()(r, c));
  return m;
}

json pose_json(const Eigen::Isometry3d& t) {
  const Eigen::Quaterniond q(t.linear());
  const Eigen::Vector3d p = t.translation();
  return {{"position", {p.x(), p.y(), p.z()}}, {"orientation", {q.x(), q.y(), q.z(), q.w()}}};
}

}  // namespace

const engine::RoleBinding* first(const std::vector<engine::RoleBinding>& roles, Role role) {
  for (const auto& b : roles)
    if (b.role == role) return &b;
  return nullptr;
}

namespace {

// The figures a person reads (Role::Figure and Role::Doubt), each in its unit, in the order the nodes declare them.
json figures_json(const Capture& cap, const std::vector<engine::RoleBinding>& roles) {
  json out = json::array();
  for (const auto& b : roles) {
    if (b.role != Role::Figure && b.role != Role::Doubt) continue;
    auto n = cap.nodes.find(b.node);
    if (n == cap.nodes.end()) continue;
    const json v = n->second.metrics.value(b.name, json());
    json f = {{"label", b.metric.label}, {"unit", b.metric.unit}, {"decimals", b.metric.decimals},
              {"value", v.is_number() ? json(v.get<double>() * b.metric.scale) : json()}};
    if (b.role == Role::Doubt) f["limit"] = b.metric.limit;
    out.push_back(f);
  }
  return out;
}

// Where each standpoint is and which way it looks: x y z, then the unit direction.
std::shared_ptr<Buffer> standpoint_buffer(const PointCloud& c) {
  auto b = std::make_shared<Buffer>();
  b->stride = 6;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3f d = c.has_normals() ? c.normals[i] : Eigen::Vector3f::UnitX();
    for (float f : {c.points[i].x(), c.points[i].y(), c.points[i].z(), d.x(), d.y(), d.z()}) put(b->bytes, f);
    ++b->count;
  }
  b->total = c.size();
  return b;
}

// The coverage figures (Role::UnseenShare, UnseenCells, ReachableCells) of the node that declares the share, or
// null when the graph measures none.
json coverage_json(const Capture& cap, const std::vector<engine::RoleBinding>& roles) {
  const auto* share = first(roles, Role::UnseenShare);
  if (!share || !cap.nodes.count(share->node)) return json();
  const auto& metrics = cap.nodes.at(share->node).metrics;
  auto count = [&](Role r) {
    for (const auto& b : roles)
      if (b.role == r && b.node == share->node) return metrics.value(b.name, json());
    return json();
  };
  const json v = metrics.value(share->name, json());
  json out = {{"node", share->node}, {"share", v}, {"unseen", count(Role::UnseenCells)},
              {"reachable", count(Role::ReachableCells)}, {"done_below", share->metric.limit}};
  out["done"] = v.is_number() && v.get<double>() < share->metric.limit;
  return out;
}

}  // namespace

std::uint64_t next_buffer_version() { return g_version++; }

json buffer_json(const std::string& name, const Buffer& b) {
  return {{"url", "/api/buffer/" + name + "?v=" + std::to_string(b.version)}, {"count", b.count},
          {"stride", b.stride}, {"version", b.version}, {"total", b.total}};
}

std::shared_ptr<Scene> make_scene(const Capture& cap, const std::vector<engine::RoleBinding>& roles,
                                  const SceneOptions& opt, const Scene* previous) {
  auto scene = std::make_shared<Scene>();
  json& m = scene->meta;
  auto input = [&](Role r) {
    const auto* b = first(roles, r);
    return b ? cap.input(b->node, b->name) : nullptr;
  };
  const auto* result = first(roles, Role::MapToBase);
  const std::string reg = result && cap.nodes.count(result->node) ? result->node : "";
  Eigen::Isometry3d map_to_base = Eigen::Isometry3d::Identity();
  std::shared_ptr<const RigidTransform> reg_t;
  if (!reg.empty()) {
    auto v = cap.values.find(reg + "." + result->name);
    if (v != cap.values.end()) reg_t = as<RigidTransform>(v->second);
    if (reg_t) map_to_base = reg_t->transform;
    scene->basis.map_to_base = map_to_base;
    scene->basis.registered = reg_t != nullptr;
    if (reg_t) scene->basis.map_frame = reg_t->source_frame;
    m["register"] = {{"node", reg}, {"metrics", cap.nodes.at(reg).metrics}};
    if (reg_t) m["register"]["map_to_base"] = matrix_json(map_to_base);
  }
  m["figures"] = figures_json(cap, roles);
  m["frame"] = reg_t ? reg_t->target_frame : "map";

  // Each buffer is rebuilt only when the values it is made of are other objects than last time.
  auto reuse = [&](const std::string& name, std::vector<DataPtr> from) {
    scene->sources[name] = from;
    if (!previous) return false;
    auto ps = previous->sources.find(name);
    auto pb = previous->buffers.find(name);
    if (ps == previous->sources.end() || pb == previous->buffers.end() || ps->second != from) return false;
    scene->buffers[name] = pb->second;
    return true;
  };

  if (!reg.empty()) {
    auto map = as<PointCloud>(input(Role::Map));
    if (map && !reuse("map", {map, reg_t})) {
      auto b = cloud_buffer(*map, map_to_base, opt.max_map_points);
      b->version = g_version++;
      scene->buffers["map"] = b;
    }
    if (map && map->has_colors() && !reuse("map_colors", {map})) {
      auto b = colour_buffer(*map, opt.max_map_points);
      b->version = g_version++;
      scene->buffers["map_colors"] = b;
    }
    if (map) m["map_points"] = map->size();
    // The robot's sampled points (the page's distance colours; drawn when no model is wired) and its surface.
    auto robot = as<PointCloud>(input(Role::RobotSurface));
    scene->basis.robot = robot;
    auto model = as<RobotModel>(input(Role::Robot));
    if (robot && !reuse("robot", {robot})) {
      auto b = cloud_buffer(*robot, Eigen::Isometry3d::Identity(), opt.max_robot_points);
      b->version = g_version++;
      scene->buffers["robot"] = b;
    }
    if (model && !reuse("robot_mesh", {model})) {
      auto b = triangle_buffer(*model, opt.max_robot_triangles);
      b->version = g_version++;
      scene->buffers["robot_mesh"] = b;
    }
    auto seed = as<RigidTransform>(input(Role::Seed));
    if (seed) {
      m["seed"] = pose_json(seed->transform);  // base -> map, as the seed file holds it
      m["seed_in_base"] = matrix_json(map_to_base * seed->transform);
    }
  }

  // The workspace a node saves, with padding, edits and zones (its .bt and .ot writers save one map: the
  // first by node id is shown), and the workspace before padding.
  std::shared_ptr<const OccupancyMap> occ, unpadded = as<OccupancyMap>(input(Role::Unpadded));
  for (const auto& b : roles)
    if (b.role == Role::Workspace && !occ) occ = as<OccupancyMap>(cap.input(b.node, b.name));
  scene->basis.workspace = occ;
  if (occ && occ->tree) {
    if (!reuse("voxels", {occ})) {
      auto b = voxel_buffer(*occ->tree);
      b->version = g_version++;
      scene->buffers["voxels"] = b;
    }
    m["resolution"] = occ->tree->getResolution();
  }
  m["leaf"] = unpadded && unpadded->tree ? unpadded->tree->getResolution() : m.value("resolution", 0.05);
  scene->basis.leaf = m["leaf"].get<double>();
  // Free and unknown space only for a map that knows free space: one that was ray-cast.
  bool raycast = false;
  for (const auto& b : roles)
    if (b.role == Role::FreeSpace && cap.nodes.count(b.node) && cap.nodes.at(b.node).metrics.value(b.name, 0) > 0)
      raycast = true;
  const bool kept = raycast && reuse("free", {occ}) & reuse("unknown", {occ});
  if (occ && occ->tree && raycast && !kept) {
    Space sp = space_buffers(*occ->tree, m["leaf"].get<double>(), opt.max_space_points);
    sp.free->version = g_version++;
    sp.unknown->version = g_version++;
    scene->buffers["free"] = sp.free;
    scene->buffers["unknown"] = sp.unknown;
  }

  // Coverage: its figures, the unseen cells and the standpoints (base frame, as the node gives them).
  m["coverage"] = coverage_json(cap, roles);
  auto output = [&](Role r) -> std::shared_ptr<const PointCloud> {
    const auto* b = first(roles, r);
    if (!b) return nullptr;
    auto v = cap.values.find(b->node + "." + b->name);
    return v == cap.values.end() ? nullptr : as<PointCloud>(v->second);
  };
  // A save re-runs the coverage node (the workspace is its input) but mostly leaves its result as it was: a buffer
  // of the same bytes keeps its version, so the page fetches nothing and redraws only what the save changed.
  auto unless_same = [&](const std::string& name, std::shared_ptr<Buffer> b) {
    const auto old = previous ? previous->buffers.find(name) : scene->buffers.end();
    if (previous && old != previous->buffers.end() && old->second->bytes == b->bytes && old->second->stride == b->stride) {
      scene->buffers[name] = old->second;
      return;
    }
    b->version = g_version++;
    scene->buffers[name] = b;
  };
  if (auto unseen = output(Role::Unseen); unseen && !reuse("unseen", {unseen}))
    unless_same("unseen", cloud_buffer(*unseen, Eigen::Isometry3d::Identity(), opt.max_space_points));
  if (auto stands = output(Role::Standpoints); stands && !reuse("standpoints", {stands}))
    unless_same("standpoints", standpoint_buffer(*stands));

  json bufs = json::object();
  for (const auto& [name, b] : scene->buffers) bufs[name] = buffer_json(name, *b);
  m["buffers"] = bufs;
  json nodes = json::object();
  for (const auto& [id, n] : cap.nodes) nodes[id] = {{"type", n.type}, {"cached", n.cached}};
  m["nodes"] = nodes;
  return scene;
}

}  // namespace cellmap::serve
