#pragma once
// Blocking TCP with a timeout on every wait (poll), so no network call can hang a node or a test.
#include <chrono>
#include <cstddef>
#include <string>

#include "wire.hpp"

namespace cellmap::hl2ss {

using Seconds = std::chrono::duration<double>;

// What went wrong on a connection: the peer closed it, a wait timed out, or the system refused.
struct NetError : Error {
  enum Kind { closed, timeout, refused, other };
  NetError(Kind k, const std::string& what) : Error(what), kind(k) {}
  Kind kind;
};

class Socket {
 public:
  Socket() = default;
  explicit Socket(int fd) : fd_(fd) {}
  Socket(Socket&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
  Socket& operator=(Socket&& o) noexcept;
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  ~Socket() { close(); }

  // Connects to host:port (a name or an address) within `timeout`; throws NetError naming host:port.
  static Socket connect(const std::string& host, int port, Seconds timeout);

  void send_all(const void* data, std::size_t n, Seconds timeout);
  void send_all(const Bytes& b, Seconds timeout) { send_all(b.data(), b.size(), timeout); }
  // Exactly n bytes, each wait at most `timeout`; NetError closed when the peer ends the stream first, with the
  // count received in `got` (when given).
  void recv_exact(void* out, std::size_t n, Seconds timeout, std::size_t* got = nullptr);
  // Whether bytes (or the peer's close) are there to read within `timeout`.
  bool readable(Seconds timeout);
  // Waits until the peer closes (or sends), at most `timeout`: true when it closed.
  bool wait_closed(Seconds timeout);
  // Whether more bytes arrive within `timeout` (false when the peer closes or stays silent).
  bool more_data(Seconds timeout);
  bool valid() const { return fd_ >= 0; }
  void close();

 private:
  int fd_ = -1;
};

// A listener on 127.0.0.1 only (the replay server never listens elsewhere).
class Listener {
 public:
  explicit Listener(int port);  // 0: any free port
  Listener(Listener&& o) noexcept : fd_(o.fd_), port_(o.port_) { o.fd_ = -1; }
  ~Listener();
  int port() const { return port_; }
  // A connection, or an invalid Socket when none came within `timeout`.
  Socket accept(Seconds timeout);

 private:
  int fd_ = -1;
  int port_ = 0;
};

}  // namespace cellmap::hl2ss
