#pragma once
// Building and inspecting OcTrees directly: sorted bulk insertion, setting a node at any depth, cell counts.
#include <octomap/OcTree.h>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace cellmap::occupancy {

// OctoMap's sensor model; the defaults are OctoMap's own.
struct SensorModel {
  double prob_hit = 0.7;
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  double occupancy_threshold = 0.5;
};

std::unique_ptr<octomap::OcTree> make_tree(double resolution, const SensorModel& model);
// A tree with `like`'s sensor model at another resolution.
std::unique_ptr<octomap::OcTree> make_tree_like(const octomap::OcTree& like, double resolution);
SensorModel sensor_model_of(const octomap::OcTree& tree);

// Inserts finest-level cells given as (morton code, log-odds), sorted by morton code and unique, into an
// EMPTY tree, walking a path stack instead of descending from the root per cell; then fixes inner nodes
// and prunes, so the result is the same tree updateNode would have produced.
void insert_sorted_cells(octomap::OcTree& tree, const std::vector<std::pair<std::uint64_t, float>>& cells);

// Makes the node at `depth` that contains `key` a leaf holding `log_odds`: pruned ancestors are expanded so
// their other children keep their value, and any finer nodes below it are deleted. Inner nodes are NOT
// updated: call tree.updateInnerOccupancy() after a batch.
void set_node(octomap::OcTree& tree, const octomap::OcTreeKey& key, unsigned depth, float log_odds);

// Deletes every finest cell whose centre is farther than `radius` from the origin (the robot base, for its reach),
// splitting coarse leaves that straddle the sphere; inner nodes are updated and the tree pruned. Returns the
// number of finest cells deleted.
std::uint64_t crop_to_sphere(octomap::OcTree& tree, double radius);

struct CellCounts {
  std::uint64_t occupied = 0;  // finest-resolution cells
  std::uint64_t free = 0;
  std::size_t leaves = 0;
};
CellCounts count_cells(const octomap::OcTree& tree);

// Every leaf as (depth, key, log-odds), sorted; two pruned trees with equal lists hold the same cells.
struct Leaf {
  unsigned depth;
  std::uint64_t key;
  float log_odds;
  bool operator==(const Leaf& o) const { return depth == o.depth && key == o.key && log_odds == o.log_odds; }
  bool operator<(const Leaf& o) const { return depth != o.depth ? depth < o.depth : key < o.key; }
};
std::vector<Leaf> leaves_of(const octomap::OcTree& tree);

}  // namespace cellmap::occupancy
