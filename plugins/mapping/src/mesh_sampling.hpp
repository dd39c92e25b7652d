#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/mesh.hpp"
#include "cellmap/kit/huge_pages.hpp"

namespace cellmap::mapping {

// Triangles are sampled a block at a time: first how many samples each block gets (a multinomial over the
// blocks' areas), then that many draws inside the block. A block's triangles, vertices and cumulative areas fit
// in L2, so a draw costs no DRAM miss; drawing straight from the whole mesh cost four. Every block draws from
// its own generator seeded by (seed, block), so the same seed gives the same points whatever the thread count.
constexpr std::size_t kTriangleBlock = 4096;

enum class SampleNormals { None, Face, Vertex };

struct SampleOptions {
  std::size_t count = 0;
  std::uint64_t seed = 0;
  SampleNormals normals = SampleNormals::None;
};

// Every triangle's area and the sums the sampler draws from. Areas are kept as float: half the memory traffic of
// double, and a relative error of 6e-8 in a triangle's share no sample count could show.
struct MeshAreas {
  kit::HugeVector<float> area;      // 0 for a degenerate triangle
  std::vector<double> block_total;  // block b covers triangles [b * kTriangleBlock, (b + 1) * kTriangleBlock)
  double total = 0;
  std::size_t degenerate = 0;  // triangles of area 0
};

// Throws Error naming `what` and the first triangle with a non-finite vertex, or an index out of range.
MeshAreas measure_areas(const TriangleMesh& mesh, int threads, const std::string& what);
std::vector<double> triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what);

// Number of samples for `density` points per square metre on `area` square metres (rounded to nearest).
std::size_t count_for_density(double area, double density);

// Independent uniform samples on the surface; a triangle of area 0 never yields one. The points come grouped by
// block of triangles (the set is uniform, the order is not shuffled). `triangle_of_point`, when given, receives
// the triangle each point came from. Throws Error naming `what` for an empty mesh, a mesh of zero area, or
// Vertex normals without vertex normals.
PointCloud sample_mesh(const TriangleMesh& mesh, const MeshAreas& areas, const SampleOptions& options, int threads,
                       const std::string& what, std::vector<std::uint32_t>* triangle_of_point = nullptr);
PointCloud sample_mesh(const TriangleMesh& mesh, const SampleOptions& options, int threads, const std::string& what,
                       std::vector<std::uint32_t>* triangle_of_point = nullptr);

}  // namespace cellmap::mapping
