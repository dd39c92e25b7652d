#pragma once
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace cellmap {

// Base of every value that flows between nodes. Values are shared and immutable once published:
// a consumer that wants to change one makes its own copy, so fan-out costs nothing.
struct Data {
  virtual ~Data() = default;
  virtual std::string_view type_name() const = 0;
  // Approximate heap size, for the run report's provenance and memory accounting.
  virtual std::size_t bytes() const { return 0; }
  // One short line for logs, e.g. "1204332 points, normals".
  virtual std::string summary() const { return {}; }
};

using DataPtr = std::shared_ptr<const Data>;

// Put in a struct deriving from Data to give it its graph type name.
#define CELLMAP_DATA_TYPE(NAME)                                        \
  static constexpr std::string_view kType = NAME;                      \
  std::string_view type_name() const override { return kType; }

// A type as the registry knows it; a plugin may add its own.
struct TypeSpec {
  std::string name;
  std::string doc;
};

}  // namespace cellmap
