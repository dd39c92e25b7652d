#pragma once
// Running a reader with little address space left, so that a test shows a header's claim is checked before
// anything is allocated: the call runs in a forked child whose RLIMIT_AS is what the process already maps plus
// `headroom_mb`; an allocation the file cannot fill then fails (std::bad_alloc, or the child dies) instead of
// passing unnoticed on a machine with memory to spare. Header only: a plugin's test includes it without linking.
//   const auto r = cellmap::testing::run_with_memory_limit([&] { read_pcd(file); });
//   EXPECT_EQ(r.outcome, Outcome::Refused) << r.message;
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <string>

#include "cellmap/error.hpp"

namespace cellmap::testing {

enum class Outcome { Refused, Returned, OutOfMemory, OtherException, Died, NotRun };

struct LimitedRun {
  Outcome outcome = Outcome::NotRun;
  std::string message;  // the Error's text (Refused), the exception's (OtherException), the signal (Died)
};

inline const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::Refused: return "refused";
    case Outcome::Returned: return "returned";
    case Outcome::OutOfMemory: return "out of memory";
    case Outcome::OtherException: return "another exception";
    case Outcome::Died: return "died";
    default: return "not run";
  }
}

// AddressSanitizer reserves terabytes of shadow memory: under it an address-space limit means nothing.
inline bool memory_limit_works() {
#if defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#else
  return true;
#endif
#else
  return true;
#endif
}

// Bytes of address space the process maps now (VmSize).
inline std::size_t mapped_bytes() {
  std::ifstream in("/proc/self/statm");
  std::size_t pages = 0;
  in >> pages;
  return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

template <class F>
LimitedRun run_with_memory_limit(F&& f, std::size_t headroom_mb = 256) {
  LimitedRun r;
  int fds[2];
  if (::pipe(fds) != 0) return r;
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return r;
  if (pid == 0) {
    ::close(fds[0]);
    const rlim_t limit = mapped_bytes() + headroom_mb * (1u << 20);
    const rlimit rl{limit, limit};
    ::setrlimit(RLIMIT_AS, &rl);
    char code = 0;
    std::string msg;
    try {
      f();
      code = static_cast<char>(Outcome::Returned);
    } catch (const cellmap::Error& e) {
      code = static_cast<char>(Outcome::Refused);
      msg = e.what();
    } catch (const std::bad_alloc&) {
      code = static_cast<char>(Outcome::OutOfMemory);
    } catch (const std::exception& e) {
      code = static_cast<char>(Outcome::OtherException);
      msg = e.what();
    }
    const std::string out = code + msg;
    const ssize_t wrote = ::write(fds[1], out.data(), out.size());
    ::_exit(wrote == static_cast<ssize_t>(out.size()) ? 0 : 1);
  }
  ::close(fds[1]);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFSIGNALED(status) || got.empty()) {
    r.outcome = Outcome::Died;
    r.message = WIFSIGNALED(status) ? std::string("signal ") + std::to_string(WTERMSIG(status)) : "no report";
    return r;
  }
  r.outcome = static_cast<Outcome>(got[0]);
  r.message = got.substr(1);
  return r;
}

}  // namespace cellmap::testing
