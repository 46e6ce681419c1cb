#pragma once
// The one entry point of a dofgraph plugin: a shared library listed in a graph file's
// "plugins" exports
//
//   extern "C" const DofgraphPluginInfo* dofgraph_plugin_entry(void);
//
// returning a static DofgraphPluginInfo. The host checks api_version against
// DOFGRAPH_PLUGIN_API_VERSION before it calls register_passes with its dof::PassRegistry*;
// the plugin adds its PassTypes there. Its passes' shaders are looked up in shader_dir (an
// absolute path, or one relative to the library's folder; null or "" where it ships none)
// after the host's shaders/. A plugin is built with the same compiler and headers as the host
// (the C++ types it registers cross the boundary): find_package(dofgraph) gives them.
#include <cstdint>

// 2: PassContext::runKind and Pass::refinement (the viewer's progressive runs).
// 3: DofgraphPluginInfo::shader_dir; headers by part ("graph/registry.h").
// 4: internal slots (SlotDir::Internal) in place of the "scratch_bytes" report;
//    PassContext::resizeTexture and beginStage.
// 5: a slot sized as the pass runs declares its estimate a pixel (BufferSize::dynamic(n),
//    TextureSize::atRun(n)), which the memory check counts before anything is made.
// 6: Resource::uniformAlpha, what a producer knows on the CPU of a texture's alpha this run.
#define DOFGRAPH_PLUGIN_API_VERSION 6u

extern "C" {
struct DofgraphPluginInfo {
  uint32_t api_version;
  const char* name;
  void (*register_passes)(void* pass_registry);
  const char* shader_dir;
};
typedef const DofgraphPluginInfo* (*DofgraphPluginEntry)(void);
}

#define DOFGRAPH_PLUGIN_ENTRY_NAME "dofgraph_plugin_entry"
