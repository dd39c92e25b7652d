#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>

namespace cellmap::engine {

// Resident memory and process CPU time, read from the kernel.
std::int64_t current_rss_bytes();
std::int64_t peak_rss_bytes();
double process_cpu_seconds();

// A background thread that samples memory ten times a second and calls `tick` (progress printing) five times a
// second. Sampling faster (every 20 ms) cost a 10-node chain over 10M points 4% of its time on a 2-core machine.
class Monitor {
 public:
  explicit Monitor(std::function<void(std::int64_t rss)> sample, std::function<void()> tick);
  ~Monitor();

 private:
  std::function<void(std::int64_t)> sample_;
  std::function<void()> tick_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace cellmap::engine
