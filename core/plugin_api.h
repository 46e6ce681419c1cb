#pragma once
// The one entry point of a dofgraph plugin: a shared library listed in a graph file's
// "plugins" exports
//
//   extern "C" const DofgraphPluginInfo* dofgraph_plugin_entry(void);
//
// returning a static DofgraphPluginInfo. The host checks api_version against
// DOFGRAPH_PLUGIN_API_VERSION before it calls register_passes with its dof::PassRegistry*;
// the plugin adds its PassTypes there. A plugin is built with the same compiler and headers
// as the host (the C++ types it registers cross the boundary).
#include <cstdint>

// 2: PassContext::runKind and Pass::refinement (the viewer's progressive runs).
#define DOFGRAPH_PLUGIN_API_VERSION 2u

extern "C" {
struct DofgraphPluginInfo {
  uint32_t api_version;
  const char* name;
  void (*register_passes)(void* pass_registry);
};
typedef const DofgraphPluginInfo* (*DofgraphPluginEntry)(void);
}

#define DOFGRAPH_PLUGIN_ENTRY_NAME "dofgraph_plugin_entry"
