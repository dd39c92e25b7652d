#include "monitor.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdio>

namespace cellmap::engine {

std::int64_t current_rss_bytes() {
  long pages = 0, rss = 0;
  if (FILE* f = std::fopen("/proc/self/statm", "r")) {
    if (std::fscanf(f, "%ld %ld", &pages, &rss) != 2) rss = 0;
    std::fclose(f);
  }
  return static_cast<std::int64_t>(rss) * sysconf(_SC_PAGESIZE);
}

std::int64_t peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::int64_t>(u.ru_maxrss) * 1024;
}

double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

Monitor::Monitor(std::function<void(std::int64_t)> sample, std::function<void()> tick)
    : sample_(std::move(sample)), tick_(std::move(tick)) {
  thread_ = std::thread([this] {
    int n = 0;
    std::unique_lock<std::mutex> lock(mu_);
    while (!stop_) {
      cv_.wait_for(lock, std::chrono::milliseconds(100));
      if (stop_) break;
      sample_(current_rss_bytes());
      if (++n % 2 == 0) tick_();
    }
  });
}

Monitor::~Monitor() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

}  // namespace cellmap::engine
