#include "tree_ops.hpp"

#include <algorithm>
#include <cmath>

#include "key_table.hpp"

namespace cellmap::occupancy {

std::unique_ptr<octomap::OcTree> make_tree(double resolution, const SensorModel& m) {
  auto t = std::make_unique<octomap::OcTree>(resolution);
  t->setProbHit(m.prob_hit);
  t->setProbMiss(m.prob_miss);
  t->setClampingThresMin(m.clamp_min);
  t->setClampingThresMax(m.clamp_max);
  t->setOccupancyThres(m.occupancy_threshold);
  return t;
}

SensorModel sensor_model_of(const octomap::OcTree& t) {
  SensorModel m;
  m.prob_hit = t.getProbHit();
  m.prob_miss = t.getProbMiss();
  m.clamp_min = t.getClampingThresMin();
  m.clamp_max = t.getClampingThresMax();
  m.occupancy_threshold = t.getOccupancyThres();
  return m;
}

std::unique_ptr<octomap::OcTree> make_tree_like(const octomap::OcTree& like, double resolution) {
  return make_tree(resolution, sensor_model_of(like));
}

void insert_sorted_cells(octomap::OcTree& tree, const std::vector<std::pair<std::uint64_t, float>>& cells) {
  if (cells.empty()) return;
  const unsigned D = tree.getTreeDepth();  // 16
  // The root only comes into being through the public update API.
  tree.setNodeValue(unpack(from_morton(cells.front().first)), cells.front().second, true);
  std::vector<octomap::OcTreeNode*> path(D + 1, nullptr);
  path[0] = tree.getRoot();
  std::uint64_t prev = 0;
  bool first = true;
  for (const auto& [m, value] : cells) {
    // Depth of the deepest node shared with the previous cell: nodes path[0..shared] are reusable.
    unsigned shared = 0;
    if (!first) {
      std::uint64_t diff = m ^ prev;
      int top = 63 - __builtin_clzll(diff);  // diff != 0: cells are unique
      shared = D - 1 - unsigned(top / 3);
    }
    for (unsigned d = shared; d < D; ++d) {
      unsigned idx = unsigned(m >> (3 * (D - 1 - d))) & 7u;
      octomap::OcTreeNode* n = path[d];
      path[d + 1] = tree.nodeChildExists(n, idx) ? tree.getNodeChild(n, idx) : tree.createNodeChild(n, idx);
    }
    path[D]->setLogOdds(value);
    prev = m;
    first = false;
  }
  tree.updateInnerOccupancy();
  tree.prune();
}

namespace {

// Removes everything below `node`. OctoMap frees a child array only in pruneNode (a node destroyed with one
// still allocated trips an assertion), so the subtree is made collapsible bottom-up and pruned.
void collapse(octomap::OcTree& tree, octomap::OcTreeNode* node) {
  if (!tree.nodeHasChildren(node)) return;
  for (unsigned i = 0; i < 8; ++i) {
    octomap::OcTreeNode* c =
        tree.nodeChildExists(node, i) ? tree.getNodeChild(node, i) : tree.createNodeChild(node, i);
    collapse(tree, c);
    c->setLogOdds(0.0f);
  }
  tree.pruneNode(node);
}

}  // namespace

void set_node(octomap::OcTree& tree, const octomap::OcTreeKey& key, unsigned depth, float log_odds) {
  const unsigned D = tree.getTreeDepth();
  if (!tree.getRoot()) {
    // Creates the root; the finest cell made on the way is deleted again below when depth < D.
    tree.setNodeValue(key, log_odds, true);
  }
  octomap::OcTreeNode* node = tree.getRoot();
  bool fresh = false;
  for (unsigned d = 0; d < depth; ++d) {
    unsigned idx = 0;
    unsigned bit = D - 1 - d;
    if (key[0] & (1u << bit)) idx |= 1;
    if (key[1] & (1u << bit)) idx |= 2;
    if (key[2] & (1u << bit)) idx |= 4;
    if (!tree.nodeChildExists(node, idx)) {
      if (!tree.nodeHasChildren(node) && !fresh) {
        tree.expandNode(node);  // a pruned leaf: its value lives on in the other children
      } else {
        tree.createNodeChild(node, idx);
        fresh = true;
      }
    }
    node = tree.getNodeChild(node, idx);
  }
  collapse(tree, node);
  node->setLogOdds(log_odds);
}

namespace {

// Copies the cube (centre c, half size h, at `depth`) holding `log_odds` into `out` where it lies within the
// sphere: whole when all of it does, split into its eight children when it straddles, dropped when outside; a
// finest cell goes by its centre. Returns the finest cells dropped.
std::uint64_t copy_within(octomap::OcTree& out, const octomap::point3d& c, double h, unsigned depth, float log_odds,
                          double r2) {
  const unsigned D = out.getTreeDepth();
  double near2 = 0, far2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::abs(double(c(a))) - (depth == D ? 0.0 : h), hi = std::abs(double(c(a))) + h;
    near2 += lo > 0 ? lo * lo : 0;
    far2 += hi * hi;
  }
  if (near2 > r2) return std::uint64_t(1) << (3 * (D - depth));
  if (far2 <= r2 || depth == D) {
    // Not coordToKey(c, depth): it shifts the signed cell index left, undefined for negative coordinates before
    // C++20 (UBSan, the ray-cast pipeline fixture); the unsigned key adjusted to the depth is the same key.
    set_node(out, out.adjustKeyAtDepth(out.coordToKey(c), depth), depth, log_odds);
    return 0;
  }
  std::uint64_t dropped = 0;
  const double q = h / 2;
  for (int i = 0; i < 8; ++i) {
    const octomap::point3d child(c.x() + ((i & 1) ? q : -q), c.y() + ((i & 2) ? q : -q), c.z() + ((i & 4) ? q : -q));
    dropped += copy_within(out, child, q, depth + 1, log_odds, r2);
  }
  return dropped;
}

}  // namespace

std::uint64_t crop_to_sphere(octomap::OcTree& tree, double radius) {
  // Built afresh rather than by deleteNode, whose pruned-node handling trips liboctomap's own assertions here.
  auto out = make_tree_like(tree, tree.getResolution());
  std::uint64_t dropped = 0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    dropped += copy_within(*out, it.getCoordinate(), it.getSize() / 2, it.getDepth(), it->getLogOdds(),
                           radius * radius);
  out->updateInnerOccupancy();
  out->prune();
  tree.swapContent(*out);
  return dropped;
}

CellCounts count_cells(const octomap::OcTree& tree) {
  CellCounts c;
  const unsigned D = tree.getTreeDepth();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    std::uint64_t cells = std::uint64_t(1) << (3 * (D - it.getDepth()));
    if (tree.isNodeOccupied(*it)) c.occupied += cells; else c.free += cells;
    ++c.leaves;
  }
  return c;
}

std::vector<Leaf> leaves_of(const octomap::OcTree& tree) {
  std::vector<Leaf> out;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    out.push_back({it.getDepth(), pack(it.getKey()), it->getLogOdds()});
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cellmap::occupancy
