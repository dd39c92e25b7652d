#pragma once
#include <string>

namespace cellmap::serve {

// Who may write. On a loopback address only this machine can reach the server; the Host header must name it
// (a page on another site that resolves its own name to 127.0.0.1 cannot talk to it). Any other address needs
// the token printed at start on every write.
class Access {
 public:
  Access(std::string host, int port);

  bool loopback() const { return token_.empty(); }
  void set_port(int port) { port_ = port; }  // the one bound, when --port 0 asked for any
  const std::string& token() const { return token_; }
  // Reads: false when the Host header does not name this server (loopback only).
  bool host_ok(const std::string& host_header) const;
  // Writes: also the token, when there is one (compared in constant time).
  bool write_ok(const std::string& host_header, const std::string& token_header) const;

  static bool is_loopback(const std::string& host);

 private:
  std::string host_;
  int port_;
  std::string token_;
};

}  // namespace cellmap::serve
