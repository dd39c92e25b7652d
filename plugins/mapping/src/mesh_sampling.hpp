#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cellmap/types/cloud.hpp"
#include "cellmap/types/mesh.hpp"
#include "huge_pages.hpp"

namespace cellmap::mapping {

// Samples are drawn in chunks of this many, each from its own generator seeded by (seed, chunk index), so the
// same seed gives the same points whatever the thread count.
constexpr std::size_t kSampleChunk = 1u << 16;

enum class SampleNormals { None, Face, Vertex };

struct SampleOptions {
  std::size_t count = 0;
  std::uint64_t seed = 0;
  SampleNormals normals = SampleNormals::None;
};

// Walker/Vose alias table over the entries with positive weight: O(1) per draw, and an entry of weight 0 is not
// in the table at all, so it can never be drawn (no rounding can pick a degenerate triangle).
struct AliasTable {
  // One slot per positive entry, in one record so a draw touches one cache line.
  struct Slot {
    std::uint32_t threshold;  // take `own` when a uniform 32-bit value is below this, else `other`
    std::uint32_t own;        // original index of this slot's entry
    std::uint32_t other;      // original index of the alias entry
  };
  HugeVector<Slot> slots;
  double total = 0;
  std::size_t size() const { return slots.size(); }
};
AliasTable build_alias_table(const double* weights, std::size_t count);
inline AliasTable build_alias_table(const std::vector<double>& w) { return build_alias_table(w.data(), w.size()); }

// Area of every triangle; throws Error naming `what` and the triangle for a non-finite vertex.
std::vector<double> triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what);
void triangle_areas(const TriangleMesh& mesh, int threads, const std::string& what, double* out);

// Number of samples for `density` points per square metre on `area` square metres (rounded to nearest).
std::size_t count_for_density(double area, double density);

// Uniform samples on the surface. `triangle_of_point`, when given, receives the triangle each point came from.
// Throws Error naming `what` for an empty mesh, a mesh of zero area, or Vertex normals without vertex normals.
PointCloud sample_mesh(const TriangleMesh& mesh, const SampleOptions& options, int threads, const std::string& what,
                       std::vector<std::uint32_t>* triangle_of_point = nullptr);

}  // namespace cellmap::mapping
