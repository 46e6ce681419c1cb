// A plugin naming a shader folder that is not there: the host must say so when it loads.
#include "graph/plugin_api.h"

namespace {
void registerNothing(void*) {}
const DofgraphPluginInfo kInfo = {.api_version = DOFGRAPH_PLUGIN_API_VERSION,
                                  .name = "missing_shaders",
                                  .register_passes = registerNothing,
                                  .shader_dir = "no-such-folder"};
}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
