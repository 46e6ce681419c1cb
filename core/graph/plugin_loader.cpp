#include "graph/plugin_loader.h"

#include <dlfcn.h>

#include <filesystem>

#include "graph/plugin_api.h"

namespace dof {

void loadPlugins(const std::vector<std::string>& paths, PassRegistry& registry,
                 const Where& where) {
  for (const auto& path : paths) {
    const Where at = where.withField("plugins: " + path);
    if (!std::filesystem::is_regular_file(path)) fail(at, "plugin file not found");
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) fail(at, std::string("not a loadable shared library: ") + dlerror());
    auto entry = reinterpret_cast<DofgraphPluginEntry>(dlsym(handle, DOFGRAPH_PLUGIN_ENTRY_NAME));
    if (!entry) {
      dlclose(handle);
      fail(at, "the library has no " DOFGRAPH_PLUGIN_ENTRY_NAME " entry point");
    }
    const DofgraphPluginInfo* info = entry();
    if (!info || info->api_version != DOFGRAPH_PLUGIN_API_VERSION || !info->register_passes) {
      const auto version = info ? std::to_string(info->api_version) : "none";
      dlclose(handle);
      fail(at, "plugin API version " + version + ", this dofgraph needs " +
                   std::to_string(DOFGRAPH_PLUGIN_API_VERSION));
    }
    try {
      info->register_passes(&registry);
    } catch (const std::exception& e) {
      fail(at, std::string("registering its passes failed: ") + e.what());
    }
    if (info->shader_dir && *info->shader_dir) {
      const std::filesystem::path dir =
          std::filesystem::path(path).parent_path() / info->shader_dir;  // absolute stays
      if (!std::filesystem::is_directory(dir))
        fail(at, "its shader folder " + dir.string() + " does not exist");
      registry.addShaderDirectory(dir.lexically_normal().string());
    }
  }
}

}  // namespace dof
