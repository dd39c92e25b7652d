#include <fmt/format.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>

#include "cellmap/engine/engine.hpp"
#include "yaml_util.hpp"

extern char** environ;

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

int spawn_wait(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& out, const fs::path& err) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&fa, cwd.c_str());
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

std::string yaml_text(const YAML::Node& n) {
  YAML::Emitter e;
  e.SetMapFormat(YAML::Flow);
  e.SetSeqFormat(YAML::Flow);
  e << n;
  return e.c_str();
}

// Checks one expectation on a metric; returns "" when it holds.
std::string check_metric(const std::string& name, const YAML::Node& want, const nlohmann::json& metrics) {
  if (!metrics.contains(name)) {
    std::string have;
    for (auto it = metrics.begin(); it != metrics.end(); ++it) have += (have.empty() ? "" : ", ") + it.key();
    return fmt::format("metric '{}' was not reported (report has: {})", name, have);
  }
  const auto& v = metrics[name];
  if (!want.IsMap()) return fmt::format("expectation for '{}' must be a map (min/max, near/tol, equals)", name);
  if (auto eq = want["equals"]) {
    if (v.is_string()) return v.get<std::string>() == eq.Scalar() ? "" : fmt::format("{} = '{}', expected '{}'", name, v.get<std::string>(), eq.Scalar());
    if (v.is_number()) return v.get<double>() == eq.as<double>() ? "" : fmt::format("{} = {}, expected {}", name, v.dump(), eq.Scalar());
    return fmt::format("{} = {}, expected {}", name, v.dump(), eq.Scalar());
  }
  if (!v.is_number()) return fmt::format("{} = {} is not a number", name, v.dump());
  const double x = v.get<double>();
  if (auto near = want["near"]) {
    const double tol = want["tol"] ? want["tol"].as<double>() : 0.0;
    if (std::abs(x - near.as<double>()) > tol) return fmt::format("{} = {}, expected {} ± {}", name, x, near.as<double>(), tol);
  }
  if (auto lo = want["min"]; lo && x < lo.as<double>()) return fmt::format("{} = {} is below {}", name, x, lo.as<double>());
  if (auto hi = want["max"]; hi && x > hi.as<double>()) return fmt::format("{} = {} is above {}", name, x, hi.as<double>());
  return "";
}

struct Outcome {
  bool pass = true;
  std::string why;
  double seconds = 0;
};

Outcome run_fixture(const fs::path& fixture, const fs::path& runner, const std::vector<fs::path>& plugin_dirs, int jobs) {
  Outcome o;
  auto fail = [&](std::string why) {
    if (o.pass) { o.pass = false; o.why = std::move(why); }
  };
  YAML::Node f;
  try {
    f = YAML::LoadFile(fixture.string());
  } catch (const YAML::ParserException& e) {
    fail(location(fixture.string(), e.mark).str() + ": YAML syntax error: " + e.msg);
    return o;
  }
  if (!f["graph"]) {
    fail("fixture has no 'graph'");
    return o;
  }
  const fs::path dir = fixture.parent_path();
  const std::string command = f["command"] ? f["command"].Scalar() : "run";
  const YAML::Node expect = f["expect"] ? f["expect"] : YAML::Node(YAML::NodeType::Map);
  const int want_exit = expect["exit"] ? expect["exit"].as<int>() : 0;

  char tmpl[] = "/tmp/cellmap-check-XXXXXX";
  const char* made = mkdtemp(tmpl);
  if (!made) {
    fail("cannot create a temporary folder");
    return o;
  }
  const fs::path tmp = made;
  const fs::path out_dir = tmp / "out";
  std::vector<std::string> args = {fs::absolute(runner).string()};
  for (const auto& d : plugin_dirs) { args.push_back("--plugin-path"); args.push_back(fs::absolute(d).string()); }
  args.push_back(command);
  args.push_back(f["graph"].Scalar());
  if (command == "run") {
    args.push_back("--out");
    args.push_back(out_dir.string());
    if (jobs > 0) { args.push_back("--jobs"); args.push_back(std::to_string(jobs)); }
  }
  if (auto sets = f["set"])
    for (const auto& kv : sets) {
      args.push_back("--set");
      args.push_back(kv.first.Scalar() + "=" + (kv.second.IsScalar() ? kv.second.Scalar() : yaml_text(kv.second)));
    }
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = spawn_wait(args, dir, tmp / "stdout", tmp / "stderr");
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string err = slurp(tmp / "stderr");
  auto last_error_line = [&] {
    std::string last;
    std::istringstream is(err);
    for (std::string l; std::getline(is, l);)
      if (l.find("error") != std::string::npos) last = l;
    return last.empty() ? std::string("(no error line)") : last;
  };

  if (rc != want_exit) fail(fmt::format("exit status {}, expected {}; {}", rc, want_exit, last_error_line()));
  if (auto e = expect["error"]) {
    bool found = false;
    std::istringstream is(err);
    for (std::string l; std::getline(is, l);) found |= l == e.Scalar();
    if (!found) fail(fmt::format("no stderr line equals \"{}\"; got: {}", e.Scalar(), last_error_line()));
  }
  if (auto e = expect["error_contains"])
    if (err.find(e.Scalar()) == std::string::npos) fail(fmt::format("stderr lacks \"{}\"; got: {}", e.Scalar(), last_error_line()));
  if (auto list = expect["stderr_contains"])
    for (const auto& s : list)
      if (err.find(s.Scalar()) == std::string::npos) fail(fmt::format("stderr lacks \"{}\"", s.Scalar()));
  const bool nothing = expect["nothing_written"] ? expect["nothing_written"].as<bool>() : want_exit != 0;
  if (nothing && fs::exists(out_dir) && !fs::is_empty(out_dir)) {
    std::string names;
    for (const auto& e : fs::recursive_directory_iterator(out_dir)) names += " " + e.path().lexically_relative(out_dir).string();
    fail("the failed run left files behind:" + names);
  }
  if (auto files = expect["files"])
    for (const auto& fname : files) {
      const fs::path p = out_dir / fname.Scalar();
      std::error_code ec;
      if (!fs::exists(p, ec) || (fs::is_regular_file(p, ec) && fs::file_size(p, ec) == 0))
        fail(fmt::format("output file {} is missing or empty", fname.Scalar()));
    }
  if (auto metrics = expect["metrics"]) {
    nlohmann::json report;
    try {
      report = nlohmann::json::parse(slurp(out_dir / "run-report.json"));
    } catch (const std::exception& e) {
      fail(std::string("cannot read run-report.json: ") + e.what());
    }
    if (o.pass)
      for (const auto& kv : metrics) {
        auto why = check_metric(kv.first.Scalar(), kv.second, report["metrics"]);
        if (!why.empty()) fail(why);
      }
  }
  if (o.pass || std::getenv("CELLMAP_KEEP_CHECK") == nullptr) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
  } else {
    o.why += " (kept in " + tmp.string() + ")";
  }
  return o;
}

}  // namespace

int Engine::check(const fs::path& dir, const fs::path& runner, const std::vector<fs::path>& plugin_dirs, int jobs,
                  std::ostream& out) {
  std::vector<fs::path> fixtures;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    out << fmt::format("error: {} is not a folder\n", dir.string());
    return kExitInvalid;
  }
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name.size() > 13 && name.rfind(".fixture.yaml") == name.size() - 13)
      fixtures.push_back(e.path());
  }
  std::sort(fixtures.begin(), fixtures.end());
  int passed = 0, failed = 0;
  for (const auto& f : fixtures) {
    const auto o = run_fixture(f, runner, plugin_dirs, jobs);
    const auto rel = f.lexically_relative(dir).string();
    if (o.pass) {
      ++passed;
      out << fmt::format("PASS {} ({:.2f} s)\n", rel, o.seconds);
    } else {
      ++failed;
      out << fmt::format("FAIL {} ({:.2f} s): {}\n", rel, o.seconds, o.why);
    }
    out.flush();
  }
  out << fmt::format("{} passed, {} failed\n", passed, failed);
  return failed == 0 && passed > 0 ? kExitOk : kExitFailed;
}

}  // namespace cellmap::engine
