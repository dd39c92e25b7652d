// robot.clear_self's volume test on real robots' meshes (tests/data/robots: the UR5's and the Panda's visual
// COLLADA and collision STL meshes, the corpus iiwa's OBJ and STL), against the method it replaced in the same run: every sample of every voxel
// tested against every triangle (winding number and distance), run twice (the metric, then the voxels to free).
// The map is the hardest one: every 5 cm voxel within 30 cm of the robot's bounds occupied. Prints, per case,
// the median wall time of each (and of ours on 2 threads) and the process CPU time of the one-thread runs (the
// figure to read on a shared machine), the ratios, and how many voxels the two disagree on.
// Usage: bench_robot_volume [REPETITIONS] (default 5; the old method runs min(3, REPETITIONS) times).
#include <omp.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <set>

#include "cellmap/kit/robot_volume.hpp"
#include "description.hpp"
#include "trials.hpp"

namespace rt = cellmap::robot::test;
using cellmap::LinkShape;
using cellmap::RobotModel;
using Key = octomap::OcTreeKey;

namespace {

constexpr double kPadding = 0.02;  // robot.clear_self's default self_padding
constexpr int kSamples = 5;        // and samples

// The method before the tree: a shape test that loops over every triangle of a mesh for each point.
class BruteShape {
 public:
  BruteShape(const LinkShape& s, const Eigen::Isometry3d& in_base, double padding)
      : shape_(s, in_base, padding, 1.0), base_to_shape_(in_base.inverse()), padding_(padding) {
    if (s.kind != LinkShape::Kind::Mesh) return;
    for (const auto& v : s.mesh->vertices) vertices_.push_back(v.cast<double>()), box_.extend(vertices_.back());
    box_.min().array() -= padding, box_.max().array() += padding;
    triangles_ = &s.mesh->triangles;
  }
  bool contains(const Eigen::Vector3d& p_base) const {
    if (!triangles_) return shape_.contains(p_base);
    const Eigen::Vector3d p = base_to_shape_ * p_base;
    if (!box_.contains(p)) return false;
    double solid = 0, nearest = std::numeric_limits<double>::infinity();
    for (const auto& t : *triangles_) {
      const Eigen::Vector3d &a = vertices_[t[0]], &b = vertices_[t[1]], &c = vertices_[t[2]];
      solid += cellmap::kit::solid_angle(a - p, b - p, c - p);
      if (padding_ > 0 && nearest > padding_) nearest = std::min(nearest, cellmap::kit::point_triangle_distance(p, a, b, c));
    }
    return std::abs(solid) / (4 * M_PI) > 0.5 || nearest <= padding_;
  }
  bool may_meet(const Eigen::Vector3d& c, double r) const { return shape_.may_meet(c, r); }

 private:
  cellmap::kit::InflatedShape shape_;
  Eigen::Isometry3d base_to_shape_;
  double padding_;
  std::vector<Eigen::Vector3d> vertices_;
  Eigen::AlignedBox3d box_;
  const std::vector<std::array<std::uint32_t, 3>>* triangles_ = nullptr;
};

bool key_less(const Key& a, const Key& b) { return std::lexicographical_compare(&a.k[0], &a.k[3], &b.k[0], &b.k[3]); }

// The old loop, one call of it: the voxels whose samples meet the shapes grown by padding (+ the sample
// spacing's half diagonal when conservative).
std::vector<Key> old_voxels(const octomap::OcTree& tree, const RobotModel& robot, bool conservative) {
  const double res = tree.getResolution(), spacing = res / (kSamples - 1);
  const double grow = kPadding + (conservative ? spacing * std::sqrt(3.0) / 2 : 0.0);
  std::vector<BruteShape> shapes;
  for (const auto& l : robot.links)
    for (const auto& s : l.shapes) shapes.emplace_back(s, l.pose * s.origin, grow);
  Eigen::AlignedBox3d box = cellmap::kit::robot_bounds(robot);
  box.min().array() -= grow + res, box.max().array() += grow + res;
  std::set<Key, bool (*)(const Key&, const Key&)> found(key_less);
  const octomap::point3d lo(box.min().x(), box.min().y(), box.min().z()), hi(box.max().x(), box.max().y(), box.max().z());
  for (auto it = tree.begin_leafs_bbx(lo, hi), end = tree.end_leafs_bbx(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const Eigen::Vector3d vc(it.getX(), it.getY(), it.getZ());  // the bench's map is not pruned
    if (!box.contains(vc)) continue;
    std::vector<const BruteShape*> near;
    for (const auto& s : shapes)
      if (s.may_meet(vc, res * std::sqrt(3.0) / 2)) near.push_back(&s);
    bool hit = false;
    for (int a = 0; a < kSamples && !hit && !near.empty(); ++a)
      for (int b = 0; b < kSamples && !hit; ++b)
        for (int d = 0; d < kSamples && !hit; ++d) {
          const Eigen::Vector3d p = vc + Eigen::Vector3d(a, b, d) * spacing - Eigen::Vector3d::Constant(res / 2);
          for (const auto* s : near) hit = hit || s->contains(p);
        }
    if (hit) found.insert(it.getKey());
  }
  return {found.begin(), found.end()};
}

double cpu_since(std::clock_t c0) { return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::size_t differ(std::vector<Key> a, std::vector<Key> b) {
  std::vector<Key> d;
  std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(d), key_less);
  return d.size();
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("%-16s %6s %9s %6s %8s %9s %9s %6s %6s %9s %10s %7s %s\n", "robot", "voxels", "triangles", "freed",
              "old s", "ours 1t s", "ours 2t s", "old/1t", "old/2t", "old cpu s", "ours cpu s", "cpu old/1t",
              "differ (metric, freed)");
  std::vector<rt::Scenario> cases;
  for (const auto& sc : rt::scenarios())
    if (sc.name == "ur5" || sc.name == "panda") cases.push_back(sc);
  // The corpus's iiwa as its cells pose it: every STL open after welding (12-284 open edges each), so the winding
  // number's bound decides its balls.
  cases.push_back({"iiwa", rt::shared_data() / "robots/kuka-iiwa-bullet/model.urdf",
                   {{"lbr_iiwa_joint_2", 0.6}, {"lbr_iiwa_joint_4", -1.2}, {"lbr_iiwa_joint_6", 0.6}},
                   Eigen::Isometry3d::Identity()});
  for (const auto& sc : cases) {
    for (const auto geometry : {cellmap::robot::Geometry::Visual, cellmap::robot::Geometry::Collision}) {
      const auto robot = cellmap::robot::pose_robot(cellmap::robot::load_urdf(sc.urdf, geometry, rt::example_packages()), sc.joints);
      std::size_t triangles = 0;
      for (const auto& l : robot->links)
        for (const auto& s : l.shapes) triangles += s.mesh ? s.mesh->triangles.size() : 0;
      octomap::OcTree tree(0.05);
      const Eigen::AlignedBox3d box = cellmap::kit::robot_bounds(*robot);
      for (double x = box.min().x() - 0.3; x <= box.max().x() + 0.3; x += 0.05)
        for (double y = box.min().y() - 0.3; y <= box.max().y() + 0.3; y += 0.05)
          for (double z = box.min().z() - 0.3; z <= box.max().z() + 0.3; z += 0.05)
            tree.updateNode(octomap::point3d(x, y, z), true, true);
      tree.updateInnerOccupancy();
      std::vector<double> old_s, one_s, two_s, old_cpu, one_cpu;
      std::vector<Key> old_meeting, old_freed;
      cellmap::kit::RobotVoxels ours;
      for (int r = 0; r < reps; ++r) {
        if (r < std::min(3, reps)) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto c0 = std::clock();
          old_meeting = old_voxels(tree, *robot, false);
          old_freed = old_voxels(tree, *robot, true);
          old_s.push_back(seconds_since(t0));
          old_cpu.push_back(cpu_since(c0));
        }
        for (const int threads : {1, 2}) {
          omp_set_num_threads(threads);
          const auto t0 = std::chrono::steady_clock::now();
          const auto c0 = std::clock();
          ours = cellmap::kit::robot_voxels(tree, *robot, kPadding, kSamples);
          (threads == 1 ? one_s : two_s).push_back(seconds_since(t0));
          if (threads == 1) one_cpu.push_back(cpu_since(c0));
        }
      }
      const std::string name = sc.name + (geometry == cellmap::robot::Geometry::Visual ? " visual" : " collision");
      std::printf("%-16s %6zu %9zu %6zu %8.3f %9.4f %9.4f %5.0fx %5.0fx %9.3f %10.4f %9.0fx %zu, %zu\n", name.c_str(),
                  tree.getNumLeafNodes(), triangles, ours.conservative.size(), median(old_s), median(one_s),
                  median(two_s), median(old_s) / median(one_s), median(old_s) / median(two_s), median(old_cpu),
                  median(one_cpu), median(old_cpu) / median(one_cpu), differ(old_meeting, ours.meeting),
                  differ(old_freed, ours.conservative));
      std::fflush(stdout);
    }
  }
}
