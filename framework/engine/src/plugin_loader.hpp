#pragma once
#include <filesystem>
#include <vector>

#include "cellmap/engine/engine.hpp"
#include "registry.hpp"

namespace cellmap::engine {

// dlopens every *.so in the folders. A library is trusted only after its entry point's magic, ABI version and
// build fingerprint match this engine's; every refusal is kept with the loader's own reason.
void load_plugins(const std::vector<std::filesystem::path>& dirs, EngineRegistry& registry);

}  // namespace cellmap::engine
