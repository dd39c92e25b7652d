#include "test_context.hpp"

#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

namespace cellmap::robot::test {

TestContext::TestContext() = default;

spdlog::logger& TestContext::log() {
  static auto logger = std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
  return *logger;
}

double TestContext::real_metric(const std::string& name) const {
  const auto& v = metrics.at(name);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw Error("metric " + name + " is not a number");
}

std::vector<DataPtr> TestContext::inputs_raw(const std::string& port) const {
  auto it = in.find(port);
  return it == in.end() ? std::vector<DataPtr>{} : it->second;
}

}  // namespace cellmap::robot::test
