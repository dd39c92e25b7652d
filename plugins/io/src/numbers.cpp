#include "numbers.hpp"

#include <charconv>
#include <cmath>
#include <limits>

namespace cellmap::io {
namespace {

std::string_view strip_plus(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  return t;
}

template <class F>
bool parse_real(std::string_view tok, F& out) {
  tok = strip_plus(tok);
  if (tok.empty()) return false;
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  if (r.ec == std::errc::result_out_of_range && r.ptr == tok.data() + tok.size()) {
    // from_chars refuses under/overflow; the nearest representable value is what writers meant.
    double d = std::strtod(std::string(tok).c_str(), nullptr);
    out = static_cast<F>(d);
    return true;
  }
  if (r.ec == std::errc() && r.ptr == tok.data() + tok.size()) return true;
  // Some writers spell them "nan(ind)", "-1.#IND", "1.#INF": take them for what they are.
  if (tok.find("nan") != std::string_view::npos || tok.find("NaN") != std::string_view::npos ||
      tok.find("IND") != std::string_view::npos) {
    out = std::numeric_limits<F>::quiet_NaN();
    return true;
  }
  if (tok.find("INF") != std::string_view::npos) {
    out = tok[0] == '-' ? -std::numeric_limits<F>::infinity() : std::numeric_limits<F>::infinity();
    return true;
  }
  return false;
}

}  // namespace

bool parse_float(std::string_view tok, float& out) { return parse_real(tok, out); }
bool parse_double(std::string_view tok, double& out) { return parse_real(tok, out); }

bool parse_int(std::string_view tok, std::int64_t& out) {
  tok = strip_plus(tok);
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && !tok.empty();
}

bool parse_uint(std::string_view tok, std::uint64_t& out) {
  tok = strip_plus(tok);
  auto r = std::from_chars(tok.data(), tok.data() + tok.size(), out);
  return r.ec == std::errc() && r.ptr == tok.data() + tok.size() && !tok.empty();
}

void append_float(std::string& out, float v) {
  char buf[32];
  if (std::isnan(v)) { out += "nan"; return; }
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_double(std::string& out, double v) {
  char buf[40];
  if (std::isnan(v)) { out += "nan"; return; }
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void append_uint(std::string& out, std::uint64_t v) {
  char buf[24];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

}  // namespace cellmap::io
