#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace cellmap::mapping {

struct TextLine {
  int number = 0;  // 1-based
  std::string text;
};

// Non-empty lines that are not `#` comments, trailing '\r' removed. Throws Error "`what`: cannot open".
std::vector<TextLine> read_text_lines(const std::filesystem::path& file, const std::string& what);

// Tokens separated by commas and/or whitespace.
std::vector<std::string> split_fields(const std::string& line);

// Strict conversions: the whole token must be a finite number. Throw Error "`where`: ..." naming the token.
double parse_real(const std::string& token, const std::string& where);
long long parse_integer(const std::string& token, const std::string& where);

}  // namespace cellmap::mapping
