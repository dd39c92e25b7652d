#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace cellmap::io {

// Locale-independent, exact number parsing of one whole token (no trailing characters allowed).
bool parse_float(std::string_view tok, float& out);
bool parse_double(std::string_view tok, double& out);
bool parse_int(std::string_view tok, std::int64_t& out);
bool parse_uint(std::string_view tok, std::uint64_t& out);

// Shortest text that reads back to the same float (to_chars), appended to `out`.
void append_float(std::string& out, float v);
void append_double(std::string& out, double v);
void append_uint(std::string& out, std::uint64_t v);

}  // namespace cellmap::io
