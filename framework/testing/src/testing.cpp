#include "cellmap/testing.hpp"

#include <fmt/format.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

namespace cellmap::testing {

spdlog::logger& TestContext::log() {
  static auto logger = std::make_shared<spdlog::logger>("test", std::make_shared<spdlog::sinks::null_sink_mt>());
  return *logger;
}

std::filesystem::path TestContext::stage_file(const std::filesystem::path& final_path) {
  std::filesystem::path tmp = final_path;
  tmp += ".part";
  staged.emplace_back(tmp, final_path);
  return tmp;
}

void TestContext::commit() {
  for (const auto& [tmp, fin] : staged) std::filesystem::rename(tmp, fin);
  staged.clear();
}

double TestContext::real_metric(const std::string& name) const {
  const auto& v = metrics.at(name);
  if (auto d = std::get_if<double>(&v)) return *d;
  if (auto i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw Error("metric " + name + " is not a number");
}

std::int64_t TestContext::int_metric(const std::string& name) const { return std::get<std::int64_t>(metrics.at(name)); }

std::vector<DataPtr> TestContext::inputs_raw(const std::string& port) const {
  auto it = in.find(port);
  return it == in.end() ? std::vector<DataPtr>{} : it->second;
}

namespace {

std::string quoted(const std::string& s) { return yaml_quoted(s); }

struct Emit {
  std::string operator()(bool b) const { return b ? "true" : "false"; }
  std::string operator()(std::int64_t i) const { return std::to_string(i); }
  std::string operator()(double d) const { return fmt::format("{}", d); }
  std::string operator()(const std::string& s) const { return quoted(s); }
  std::string operator()(const std::vector<double>& v) const {
    std::string s;
    for (double d : v) s += (s.empty() ? "" : ", ") + fmt::format("{}", d);
    return "[" + s + "]";
  }
  std::string operator()(const std::vector<std::string>& v) const {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + quoted(x);
    return "[" + s + "]";
  }
  std::string operator()(const std::map<std::string, double>& m) const {
    std::string s;
    for (const auto& [k, d] : m) s += (s.empty() ? "" : ", ") + quoted(k) + ": " + fmt::format("{}", d);
    return "{" + s + "}";
  }
  std::string operator()(const std::map<std::string, std::string>& m) const {
    std::string s;
    for (const auto& [k, v] : m) s += (s.empty() ? "" : ", ") + quoted(k) + ": " + quoted(v);
    return "{" + s + "}";
  }
};

}  // namespace

std::string to_yaml(const std::map<std::string, ParamValue>& values) {
  std::string out;
  for (const auto& [name, v] : values) out += name + ": " + std::visit(Emit{}, v) + "\n";
  return out;
}

}  // namespace cellmap::testing
