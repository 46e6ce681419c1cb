// A plugin built against a future API version: the host must refuse it before calling in.
#include "graph/plugin_api.h"

namespace {
void registerNothing(void*) {}
const DofgraphPluginInfo kInfo = {.api_version = DOFGRAPH_PLUGIN_API_VERSION + 1,
                                  .name = "future",
                                  .register_passes = registerNothing,
                                  .shader_dir = nullptr};
}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
