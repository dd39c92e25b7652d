#include "plugin_loader.hpp"

#include <dlfcn.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace fs = std::filesystem;

namespace cellmap::engine {

namespace {
fs::path exe_dir() {
  std::error_code ec;
  auto p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : p.parent_path();
}
}  // namespace

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& explicit_dirs) {
  std::vector<fs::path> dirs = explicit_dirs;
  if (const char* env = std::getenv("CELLMAP_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      auto end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  dirs.push_back((exe_dir() / ".." / CELLMAP_PLUGIN_RELDIR).lexically_normal());
  std::vector<fs::path> unique;
  for (auto& d : dirs) {
    std::error_code ec;
    auto c = fs::weakly_canonical(d, ec);
    if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
  }
  return unique;
}

void load_plugins(const std::vector<fs::path>& dirs, EngineRegistry& registry) {
  static const std::string host_fp = CELLMAP_BUILD_FINGERPRINT;
  for (const auto& dir : dirs) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> libs;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.is_regular_file() && e.path().extension() == ".so") libs.push_back(e.path());
    std::sort(libs.begin(), libs.end());
    for (const auto& lib : libs) {
      const std::string name = lib.string();
      void* h = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (!h) {
        const char* why = dlerror();
        registry.fail(name, fmt::format("dlopen failed: {}", why ? why : "unknown reason"));
        continue;
      }
      auto entry = reinterpret_cast<cellmap_plugin_entry_fn>(dlsym(h, CELLMAP_PLUGIN_ENTRY_NAME));
      if (!entry) {
        const char* why = dlerror();
        registry.fail(name, fmt::format("not a cellmap plugin: {}", why ? why : "no " CELLMAP_PLUGIN_ENTRY_NAME));
        continue;
      }
      const cellmap_plugin_descriptor* d = entry();
      if (!d || d->magic != CELLMAP_PLUGIN_MAGIC) {
        registry.fail(name, "entry point returned no cellmap plugin descriptor (bad magic)");
        continue;
      }
      if (d->abi_version != CELLMAP_ABI_VERSION) {
        registry.fail(name, fmt::format("plugin ABI version {} but this runner's is {}: rebuild the plugin against "
                                        "cellmap {}", d->abi_version, CELLMAP_ABI_VERSION, CELLMAP_VERSION));
        continue;
      }
      const std::string fp = d->fingerprint ? d->fingerprint : "";
      if (fp != host_fp) {
        registry.fail(name, fmt::format("build fingerprint mismatch: plugin '{}', runner '{}'", fp, host_fp));
        continue;
      }
      registry.begin_plugin(PluginInfo{d->name ? d->name : lib.stem().string(), d->version ? d->version : "",
                                       d->summary ? d->summary : "", name, fp});
      try {
        d->register_all(&registry);
      } catch (const std::exception& e) {
        registry.fail(name, fmt::format("registration threw: {}", e.what()));
      }
      for (auto& err : registry.take_spec_errors()) registry.fail(name, err);
      registry.end_plugin();
      // Never dlclose: node factories, vtables and type names stay referenced for the process's life.
    }
  }
}

}  // namespace cellmap::engine
