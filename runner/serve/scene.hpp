#pragma once
#include <nlohmann/json.hpp>

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cellmap/data.hpp"
#include "cellmap/engine/engine.hpp"
#include "cellmap/types/cloud.hpp"
#include "cellmap/types/occupancy.hpp"

#include <Eigen/Geometry>

namespace cellmap::serve {

// What one run published, as the page needs it: every value by "node.port", and each node's type, wiring
// and figures. Filled from Engine::run's on_node hook (any thread).
class Capture {
 public:
  void add(const engine::NodeView& v);

  struct Node {
    std::string type;
    std::map<std::string, std::vector<std::string>> inputs;
    nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
    bool cached = false;
  };
  std::map<std::string, DataPtr> values;  // "node.port"
  std::map<std::string, Node> nodes;      // by id

  // The value wired into `node`'s input `port`, or null.
  DataPtr input(const std::string& node, const std::string& port) const;

 private:
  std::mutex mu_;
};

// A binary buffer the page fetches (little-endian float32 rows); its version changes when its content does.
struct Buffer {
  std::string bytes;
  std::size_t count = 0;   // rows
  std::size_t total = 0;   // what the rows were chosen from (points of the cloud, occupied leaves)
  int stride = 3;          // floats per row
  std::uint64_t version = 0;
};

// What a live walk's frames are marked against between passes (live_marks.hpp): the pass's workspace, its
// map-to-base transform and the robot's own surface, all from the pass that made the scene.
struct LiveBasis {
  std::shared_ptr<const OccupancyMap> workspace;
  std::shared_ptr<const PointCloud> robot;  // base frame
  Eigen::Isometry3d map_to_base = Eigen::Isometry3d::Identity();
  bool registered = false;
  std::string map_frame;  // the frame the transform takes points from
  double leaf = 0;  // the workspace before padding: the cells a frame marks
};

// The page's view of the cell: metadata as JSON and the map, voxel and robot buffers.
struct Scene {
  LiveBasis basis;
  nlohmann::ordered_json meta;
  // "map", "voxels", "robot", "robot_mesh", "free" and "unknown" of a ray-cast map, "unseen" and "standpoints" of
  // a graph that measures coverage
  std::map<std::string, std::shared_ptr<const Buffer>> buffers;
  // The values each buffer was made from, held so that "the same object" cannot mean a reused address.
  std::map<std::string, std::vector<DataPtr>> sources;
};

struct SceneOptions {
  std::size_t max_map_points = 500'000;   // the map cloud is decimated to at most this many points
  std::size_t max_robot_points = 60'000;
  std::size_t max_robot_triangles = 50'000;  // the robot's surface; a finer one is decimated (vertex clustering)
  std::size_t max_space_points = 300'000;  // free and unknown cells shown, each
};

// A version no buffer had before: a buffer's content changed.
std::uint64_t next_buffer_version();
// The metadata the page reads of a buffer ({url, count, stride, version, total}).
nlohmann::ordered_json buffer_json(const std::string& name, const Buffer& b);

// The first binding of a role, by node id (Engine::roles sorts them so), or null.
const engine::RoleBinding* first(const std::vector<engine::RoleBinding>& roles, Role role);

// Makes the scene from a run, each piece found by its role; buffers whose source values did not change are taken
// from `previous`.
std::shared_ptr<Scene> make_scene(const Capture& cap, const std::vector<engine::RoleBinding>& roles,
                                  const SceneOptions& opt, const Scene* previous);

}  // namespace cellmap::serve
