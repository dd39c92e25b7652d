#pragma once
#include <map>
#include <string>
#include <vector>

#include "cellmap/engine/node_cache.hpp"
#include "executor.hpp"
#include "plan.hpp"

namespace cellmap::engine {

// Each node's cache key (NodeCache), in plan.nodes order.
// `salt`, by plan index, is folded into a node's key and so into every key downstream of it.
std::vector<std::string> node_keys(const Plan& plan, const std::map<std::size_t, std::string>& salt = {});

// Puts the values of the nodes that ran into the cache, with the stamps of the files they wrote. Call it once the
// run's files are committed: only then are a writer's files in place to vouch for.
void remember(const Plan& plan, RunResult& rr, NodeCache& cache);

}  // namespace cellmap::engine
