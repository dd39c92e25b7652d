#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "file_buffer.hpp"
#include "value_codec.hpp"

namespace cellmap::io {

struct PlyProperty {
  std::string name;
  Scalar type = Scalar::F4;   // of the value, or of each list item
  bool list = false;
  Scalar count_type = Scalar::U1;
};

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
  int find(const std::string& n) const {
    for (std::size_t i = 0; i < props.size(); ++i)
      if (props[i].name == n) return static_cast<int>(i);
    return -1;
  }
};

struct PlyHeader {
  enum class Encoding { Ascii, Little, Big } encoding = Encoding::Ascii;
  std::string encoding_name;  // as the file says: ascii, binary_little_endian, binary_big_endian
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;
  int first_data_line = 0;
  int find(const std::string& n) const {
    for (std::size_t i = 0; i < elements.size(); ++i)
      if (elements[i].name == n) return static_cast<int>(i);
    return -1;
  }
};

PlyHeader parse_ply_header(const FileBuffer& f);

// One element instance: scalars[k] for scalar property k, lists[k] for list property k.
struct PlyInstance {
  std::vector<double> scalars;
  std::vector<std::vector<double>> lists;
};

// Reads the body instance by instance, in header order; truncation and bad tokens are Errors.
class PlyBody {
 public:
  PlyBody(const FileBuffer& f, const PlyHeader& h);
  // Reads instance `index` of element `e` (the next one in the file). `keep_lists` false skips list contents.
  void read(const PlyElement& e, std::uint64_t index, PlyInstance& out, bool keep_lists);
  // Skips all instances of `e`.
  void skip(const PlyElement& e);

 private:
  template <bool Big>
  void read_binary(const PlyElement& e, std::uint64_t index, PlyInstance& out, bool keep_lists);
  [[noreturn]] void truncated(const PlyElement& e, std::uint64_t index);
  const FileBuffer& f_;
  const PlyHeader& h_;
  const char* p_;
  const char* end_;
  LineCursor lines_;
};

}  // namespace cellmap::io
