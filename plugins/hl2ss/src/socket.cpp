#include "socket.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <fmt/format.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace cellmap::hl2ss {
namespace {

int wait_ms(Seconds t) { return static_cast<int>(std::max(0.0, t.count()) * 1000.0 + 0.5); }

// poll for `events`; false on timeout. EINTR restarts with the whole timeout (a bound, not an exact time).
bool wait_for(int fd, short events, Seconds timeout) {
  pollfd p{fd, events, 0};
  for (;;) {
    const int r = ::poll(&p, 1, wait_ms(timeout));
    if (r > 0) return true;
    if (r == 0) return false;
    if (errno != EINTR) throw NetError(NetError::other, std::string("poll: ") + std::strerror(errno));
  }
}

void set_nonblocking(int fd, bool on) {
  const int flags = ::fcntl(fd, F_GETFL, 0);
  ::fcntl(fd, F_SETFL, on ? flags | O_NONBLOCK : flags & ~O_NONBLOCK);
}

}  // namespace

Socket& Socket::operator=(Socket&& o) noexcept {
  if (this != &o) {
    close();
    fd_ = o.fd_;
    o.fd_ = -1;
  }
  return *this;
}

void Socket::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Socket Socket::connect(const std::string& host, int port, Seconds timeout) {
  const std::string where = fmt::format("{}:{}", host, port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    throw NetError(NetError::refused, fmt::format("{}: cannot resolve: {}", where, ::gai_strerror(rc)));
  std::string last = "no address";
  for (addrinfo* a = found; a; a = a->ai_next) {
    Socket s(::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol));
    if (!s.valid()) continue;
    set_nonblocking(s.fd_, true);
    int rc = ::connect(s.fd_, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      if (!wait_for(s.fd_, POLLOUT, timeout)) {
        last = "connect timed out";
        continue;
      }
      int err = 0;
      socklen_t len = sizeof err;
      ::getsockopt(s.fd_, SOL_SOCKET, SO_ERROR, &err, &len);
      rc = err ? -1 : 0;
      errno = err;
    }
    if (rc != 0) {
      last = std::strerror(errno);
      continue;
    }
    set_nonblocking(s.fd_, false);
    const int one = 1;
    ::setsockopt(s.fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
    ::freeaddrinfo(found);
    return s;
  }
  ::freeaddrinfo(found);
  throw NetError(NetError::refused, fmt::format("{}: cannot connect: {}", where, last));
}

void Socket::send_all(const void* data, std::size_t n, Seconds timeout) {
  const auto* p = static_cast<const char*>(data);
  while (n > 0) {
    if (!wait_for(fd_, POLLOUT, timeout)) throw NetError(NetError::timeout, "send timed out");
    const ssize_t k = ::send(fd_, p, n, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (k < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      throw NetError(NetError::closed, std::string("send: ") + std::strerror(errno));
    }
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

void Socket::recv_exact(void* out, std::size_t n, Seconds timeout, std::size_t* got) {
  auto* p = static_cast<char*>(out);
  std::size_t have = 0;
  if (got) *got = 0;
  while (have < n) {
    if (!wait_for(fd_, POLLIN, timeout))
      throw NetError(NetError::timeout, fmt::format("no data for {:.1f} s ({} of {} bytes)", timeout.count(), have, n));
    const ssize_t k = ::recv(fd_, p + have, n - have, MSG_DONTWAIT);
    if (k == 0) throw NetError(NetError::closed, fmt::format("connection closed ({} of {} bytes)", have, n));
    if (k < 0) {
      if (errno == EINTR || errno == EAGAIN || errno == EWOULDBLOCK) continue;
      throw NetError(NetError::closed, std::string("recv: ") + std::strerror(errno));
    }
    have += static_cast<std::size_t>(k);
    if (got) *got = have;
  }
}

bool Socket::readable(Seconds timeout) { return wait_for(fd_, POLLIN, timeout); }

bool Socket::wait_closed(Seconds timeout) {
  if (!wait_for(fd_, POLLIN, timeout)) return false;
  char c;
  return ::recv(fd_, &c, 1, MSG_DONTWAIT | MSG_PEEK) <= 0;
}

bool Socket::more_data(Seconds timeout) {
  if (!wait_for(fd_, POLLIN, timeout)) return false;
  char c;
  return ::recv(fd_, &c, 1, MSG_DONTWAIT | MSG_PEEK) > 0;
}

Listener::Listener(int port) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw Error(std::string("socket: ") + std::strerror(errno));
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 4) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd_);
    fd_ = -1;
    throw Error(fmt::format("127.0.0.1:{}: cannot listen: {}", port, why));
  }
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  port_ = ntohs(a.sin_port);
}

Listener::~Listener() {
  if (fd_ >= 0) ::close(fd_);
}

Socket Listener::accept(Seconds timeout) {
  if (!wait_for(fd_, POLLIN, timeout)) return Socket();
  const int fd = ::accept4(fd_, nullptr, nullptr, SOCK_CLOEXEC);
  if (fd < 0) return Socket();
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return Socket(fd);
}

}  // namespace cellmap::hl2ss
