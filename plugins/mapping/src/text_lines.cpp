#include "text_lines.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "cellmap/error.hpp"

namespace cellmap::mapping {

std::vector<TextLine> read_text_lines(const std::filesystem::path& file, const std::string& what) {
  std::ifstream in(file);
  if (!in) throw Error(what + ": cannot open");
  std::vector<TextLine> lines;
  std::string s;
  int n = 0;
  while (std::getline(in, s)) {
    ++n;
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
    std::size_t first = s.find_first_not_of(" \t");
    if (first == std::string::npos || s[first] == '#') continue;
    lines.push_back({n, s});
  }
  return lines;
}

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',' || c == ' ' || c == '\t') {
      if (!cur.empty()) out.push_back(std::move(cur));
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(std::move(cur));
  return out;
}

double parse_real(const std::string& token, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (token.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    throw Error(fmt::format("{}: '{}' is not a finite number", where, token));
  return v;
}

long long parse_integer(const std::string& token, const std::string& where) {
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(token.c_str(), &end, 10);
  if (token.empty() || *end != '\0' || errno == ERANGE)
    throw Error(fmt::format("{}: '{}' is not an integer", where, token));
  return v;
}

}  // namespace cellmap::mapping
