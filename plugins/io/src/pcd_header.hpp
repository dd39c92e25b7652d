#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "file_buffer.hpp"

namespace cellmap::io {

struct PcdField {
  std::string name;
  int size = 4;
  char type = 'F';  // F, I, U
  int count = 1;
  std::size_t offset = 0;     // bytes into one binary point
  std::size_t token = 0;      // first column in an ascii line
};

struct PcdHeader {
  std::vector<PcdField> fields;
  std::uint64_t width = 0, height = 1, points = 0;
  std::string data;            // ascii, binary, binary_compressed
  int data_line = 0;           // line of "DATA ..."
  std::size_t data_offset = 0; // byte after the DATA line
  std::size_t point_size = 0;  // bytes per binary point
  std::size_t columns = 0;     // values per ascii line
  int find(const std::string& name) const {
    for (std::size_t i = 0; i < fields.size(); ++i)
      if (fields[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

// Parses and checks the header; every inconsistency is an Error naming the file and line.
PcdHeader parse_pcd_header(const FileBuffer& f);

}  // namespace cellmap::io
