#pragma once
#include <filesystem>
#include <vector>

#include "registry.hpp"

namespace cellmap::engine {

// The folders searched, in order: each --plugin-path, each entry of CELLMAP_PLUGIN_PATH, then the folder
// installed next to the runner (<exe>/../lib/cellmap/plugins).
std::vector<std::filesystem::path> plugin_search_path(const std::vector<std::filesystem::path>& explicit_dirs);

// dlopens every *.so in the folders. A library is trusted only after its entry point's magic, ABI version and
// build fingerprint match this engine's; every refusal is kept with the loader's own reason.
void load_plugins(const std::vector<std::filesystem::path>& dirs, EngineRegistry& registry);

}  // namespace cellmap::engine
