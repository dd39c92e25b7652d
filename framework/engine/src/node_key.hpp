#pragma once
#include <string>
#include <vector>

#include "plan.hpp"

namespace cellmap::engine {

// Each node's cache key (NodeCache), in plan.nodes order.
std::vector<std::string> node_keys(const Plan& plan);

}  // namespace cellmap::engine
