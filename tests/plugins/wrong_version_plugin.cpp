// A plugin built against a future API version: the host must refuse it before calling in.
#include "plugin_api.h"

namespace {
void registerNothing(void*) {}
const DofgraphPluginInfo kInfo = {DOFGRAPH_PLUGIN_API_VERSION + 1, "future", registerNothing};
}  // namespace

extern "C" __attribute__((visibility("default"))) const DofgraphPluginInfo*
dofgraph_plugin_entry() {
  return &kInfo;
}
