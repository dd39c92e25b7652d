#include "access.hpp"

#include <fstream>
#include <stdexcept>

namespace cellmap::serve {

namespace {

std::string random_token() {
  std::ifstream f("/dev/urandom", std::ios::binary);
  unsigned char b[16];
  if (!f.read(reinterpret_cast<char*>(b), sizeof b)) throw std::runtime_error("cannot read /dev/urandom for the token");
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned char c : b) {
    s += hex[c >> 4];
    s += hex[c & 15];
  }
  return s;
}

}  // namespace

bool Access::is_loopback(const std::string& host) {
  return host == "127.0.0.1" || host == "::1" || host == "localhost";
}

Access::Access(std::string host, int port) : host_(std::move(host)), port_(port) {
  if (!is_loopback(host_)) token_ = random_token();
}

bool Access::host_ok(const std::string& h) const {
  if (!loopback()) return true;
  const std::string p = ":" + std::to_string(port_);
  return h == "127.0.0.1" + p || h == "localhost" + p || h == "[::1]" + p;
}

bool Access::write_ok(const std::string& host_header, const std::string& token_header) const {
  if (!host_ok(host_header)) return false;
  if (token_.empty()) return true;
  if (token_header.size() != token_.size()) return false;
  unsigned diff = 0;
  for (std::size_t i = 0; i < token_.size(); ++i) diff |= static_cast<unsigned>(token_[i] ^ token_header[i]);
  return diff == 0;
}

}  // namespace cellmap::serve
