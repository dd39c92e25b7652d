#pragma once
// A bounding-box tree over a mesh's triangles for the two questions a link's inside test asks of every point:
// is a triangle within r, and what is the generalised winding number. Both answers equal the plain loops over
// every triangle (up to rounding): the winding number of a node whose box does not hold the point is the solid
// angle of a fan over the node's open boundary (a patch and any surface spanning its boundary curve subtend the
// same angle from outside their hull; Jacobson, Kavan, Sorkine-Hornung 2013), which is 0 for a closed patch.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace cellmap::kit {

class TriangleBvh {
 public:
  TriangleBvh(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<std::uint32_t, 3>>& triangles);
  // Whether some triangle lies within r of p.
  bool within(const Eigen::Vector3d& p, double r) const;
  // The distance from p to the nearest triangle, or `bound` when none is nearer.
  double distance(const Eigen::Vector3d& p, double bound) const;
  // Σ solid angles / 4π: 1 inside a closed, outward-facing mesh, 0 outside, fractional near holes.
  double winding_number(const Eigen::Vector3d& p) const;
  // Whether |winding_number(p)| > 0.5, in a few microseconds: a node more than kFar times its radius from p
  // counts as its area-weighted normal at its centroid (a dipole; Barill et al. 2018), and the sum is trusted when
  // it is more than kTrust from 0.5, else winding_number(p) decides. The far field's error is far below kTrust
  // (tests: every point of a sphere, a bowl and overlapping spheres, against the loop).
  bool winding_inside(const Eigen::Vector3d& p) const;
  // What winding_inside answers all through the ball of radius r around p, which no triangle may enter: 1 (inside
  // everywhere), -1 (outside everywhere), 0 (cannot tell). Off the surface the winding number's gradient is the
  // Biot-Savart field of the open boundary (a current along each open edge; none on a closed mesh, whose number is
  // then constant), so across the ball it moves by at most r / 4π Σ length / (distance - r)² over the open edges.
  // The centre's number is the far-field estimate, trusted kTrust beyond the bound, else summed exactly.
  // winding_side(p, 0) > 0 is winding_inside(p).
  int winding_side(const Eigen::Vector3d& p, double r) const;
  // Every edge is met as often in one direction as in the other (vertices welded by position): then the winding
  // number is an integer off the surface, the same all through a ball no triangle enters.
  bool closed() const { return nodes_.empty() || nodes_[0].cap_count == 0; }

 private:
  struct Node {
    Eigen::AlignedBox3d box;
    std::uint32_t first = 0, count = 0;    // triangles_[first, first + count)
    std::uint32_t left = 0, right = 0;     // children; a leaf has none (count <= kLeaf)
    std::uint32_t cap_first = 0, cap_count = 0;  // the open boundary's directed edges in caps_
    bool use_cap = false;                  // the fan is cheaper than the triangles below
    Eigen::Vector3d area_normal = Eigen::Vector3d::Zero();  // Σ area · normal of the triangles below
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();     // their area-weighted centroid
    double area = 0;
    double reach = 0;                                       // no vertex below is farther from the centroid
  };
  struct Edge {
    std::uint64_t key;  // low vertex << 32 | high vertex
    int count;          // +1 per low -> high, -1 per high -> low
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, const std::vector<Eigen::Vector3d>& centroids,
                      std::vector<std::uint32_t>& permutation);
  void boundary(std::uint32_t node, std::vector<std::vector<Edge>>& open);
  double leaf_solid_angle(const Node& leaf, const Eigen::Vector3d& p) const;
  double node_winding(std::uint32_t node, const Eigen::Vector3d& p) const;
  double node_estimate(std::uint32_t node, const Eigen::Vector3d& p) const;
  double winding_variation(const Eigen::Vector3d& p, double r, double limit) const;
  bool node_within(std::uint32_t node, const Eigen::Vector3d& p, double r2) const;
  void node_distance(std::uint32_t node, const Eigen::Vector3d& p, double& best2) const;

  std::vector<Eigen::Vector3d> vertices_;                 // welded
  std::vector<std::array<std::uint32_t, 3>> triangles_;   // welded indices, in tree order
  std::vector<Node> nodes_;
  std::vector<std::array<std::uint32_t, 2>> caps_;
};

// The solid angle triangle abc subtends from the origin (van Oosterom and Strackee), signed by its orientation.
double solid_angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);

}  // namespace cellmap::kit
