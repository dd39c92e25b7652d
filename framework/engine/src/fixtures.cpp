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
#include "fixture_expect.hpp"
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

struct Outcome {
  bool pass = true;
  std::string why;
  double seconds = 0;
  std::vector<std::string> figures;  // "file:line:col: name = now (measured m)", for check --measure
};

Outcome run_fixture(const fs::path& fixture, const fs::path& runner, const std::vector<fs::path>& plugin_dirs, int jobs,
                    bool measure) {
  Outcome o;
  auto fail = [&](std::string why) {
    if (o.pass) { o.pass = false; o.why = std::move(why); }
  };
  // A figure that moved further from what was measured than the bound's margin fails even inside a one-sided
  // bound: the fixture no longer says what the code does, and its bound is set against a value that is gone.
  auto measured = [&](const fixture::Bound& b, const std::string& name, const nlohmann::json& now) {
    if (!now.is_number()) return;
    if (!b.measured) {
      if (b.min || b.max) o.figures.push_back(fmt::format("{}: {} = {} (no measured value)", b.where, name, now.get<double>()));
      return;
    }
    const double v = now.get<double>(), m = *b.measured;
    const double margin = std::max(0.25 * std::abs(m), 2.0 * b.spread.value_or(0.0));
    const bool drifted = std::abs(v - m) > margin * (1 + 1e-9);
    o.figures.push_back(fmt::format("{}: {} = {} (measured {}){}", b.where, name, v, m, drifted ? " DRIFTED" : ""));
    if (drifted)
      fail(fmt::format("{}: {} = {} drifted from the measured {} by more than its margin {}: measure again "
                       "(cellmap check --measure) and set its bounds near the new value",
                       b.where, name, v, m, margin));
  };
  YAML::Node f;
  try {
    f = YAML::LoadFile(fixture.string());
  } catch (const YAML::ParserException& e) {
    fail(location(fixture.string(), e.mark).str() + ": YAML syntax error: " + e.msg);
    return o;
  }
  if (const auto problems = fixture::validate(fixture.string(), f); !problems.empty()) {
    fail(problems.front() + (problems.size() > 1 ? fmt::format(" (and {} more)", problems.size() - 1) : ""));
    // --measure runs it anyway, to give the figures that unmeasured or loose bounds need.
    if (!measure || !f["graph"]) return o;
  }
  const fs::path dir = fixture.has_parent_path() ? fixture.parent_path() : fs::path(".");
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
    for (const auto& entry : files) {
      const std::string name = entry.IsScalar() ? entry.Scalar() : entry["path"].Scalar();
      const fs::path p = out_dir / name;
      std::error_code ec;
      if (!fs::exists(p, ec) || (fs::is_regular_file(p, ec) && fs::file_size(p, ec) == 0)) {
        fail(fmt::format("output file {} is missing or empty", name));
        continue;
      }
      if (entry.IsScalar()) continue;
      const auto figure = [&](const std::string& what, const YAML::Node& want, const std::string& label) {
        std::string why;
        const auto value = fixture::file_figure(p.string(), what, why);
        if (value.is_null()) return fail(fmt::format("output file {} {}", name, why));
        std::vector<std::string> unused;
        const auto b = fixture::read_bound(fixture.string(), want, label, unused);
        measured(b, label, value);
        if (auto why_not = fixture::check(label, b, value); !why_not.empty()) fail(b.where + ": " + why_not);
      };
      for (const char* fig : {"points", "leaves", "voxels"})
        if (auto want = entry[fig]) figure(fig, want, fmt::format("{} of {}", fig, name));
      if (auto keys = entry["keys"])
        for (const auto& kv : keys) figure(kv.first.Scalar(), kv.second, fmt::format("'{}' of {}", kv.first.Scalar(), name));
      if (auto list = entry["contains"]) {
        const std::string text = slurp(p);
        for (const auto& s : list)
          if (text.find(s.Scalar()) == std::string::npos) fail(fmt::format("output file {} lacks \"{}\"", name, s.Scalar()));
      }
    }
  if (auto metrics = expect["metrics"]) {
    nlohmann::json report;
    try {
      report = nlohmann::json::parse(slurp(out_dir / "run-report.json"));
    } catch (const std::exception& e) {
      fail(std::string("cannot read run-report.json: ") + e.what());
    }
    if (o.pass || measure)
      for (const auto& kv : metrics) {
        const std::string name = kv.first.Scalar();
        const auto& have = report["metrics"];
        if (!have.contains(name)) {
          std::string list;
          for (auto it = have.begin(); it != have.end(); ++it) list += (list.empty() ? "" : ", ") + it.key();
          fail(fmt::format("{}: metric '{}' was not reported (report has: {})", location(fixture.string(), kv.first).str(),
                           name, list));
          continue;
        }
        std::vector<std::string> unused;
        const auto b = fixture::read_bound(fixture.string(), kv.second, "metric '" + name + "'", unused);
        measured(b, name, have[name]);
        if (auto why = fixture::check(name, b, have[name]); !why.empty()) fail(b.where + ": " + why);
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
                  bool measure, std::ostream& out) {
  std::vector<fs::path> fixtures;
  std::error_code ec;
  const auto is_fixture = [](const fs::path& p) {
    const auto name = p.filename().string();
    return name.size() > 13 && name.rfind(".fixture.yaml") == name.size() - 13;
  };
  const bool one = fs::is_regular_file(dir, ec) && is_fixture(dir);
  if (!one && !fs::is_directory(dir, ec)) {
    out << fmt::format("error: {} is neither a folder nor a *.fixture.yaml file\n", dir.string());
    return kExitInvalid;
  }
  if (one) fixtures.push_back(dir);
  else
    for (const auto& e : fs::recursive_directory_iterator(dir, ec))
      if (e.is_regular_file() && is_fixture(e.path())) fixtures.push_back(e.path());
  std::sort(fixtures.begin(), fixtures.end());
  int passed = 0, failed = 0;
  for (const auto& f : fixtures) {
    const auto o = run_fixture(f, runner, plugin_dirs, jobs, measure);
    const auto rel = one ? f.filename().string() : f.lexically_relative(dir).string();
    if (o.pass) {
      ++passed;
      out << fmt::format("PASS {} ({:.2f} s)\n", rel, o.seconds);
    } else {
      ++failed;
      out << fmt::format("FAIL {} ({:.2f} s): {}\n", rel, o.seconds, o.why);
    }
    if (measure)
      for (const auto& line : o.figures) out << "  " << line << "\n";
    out.flush();
  }
  out << fmt::format("{} passed, {} failed\n", passed, failed);
  return failed == 0 && passed > 0 ? kExitOk : kExitFailed;
}

}  // namespace cellmap::engine
