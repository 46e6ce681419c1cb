#pragma once
#include <string>
#include <vector>

#include "base/error.h"
#include "graph/registry.h"

namespace dof {

// Loads each plugin and lets it register its pass types. The libraries stay loaded for the
// life of the process (their code backs the registered passes). Throws InputError naming
// the graph file and the plugin.
void loadPlugins(const std::vector<std::string>& paths, PassRegistry& registry, const Where& where);

}  // namespace dof
