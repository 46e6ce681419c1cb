#pragma once
// Pass types by name: the built-in ones register themselves at start-up, plugins through
// dofgraph_plugin_entry (plugin_api.h). Header-only so a plugin needs no link to the core.
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "graph/pass.h"

namespace dof {

class PassRegistry {
 public:
  void add(PassType type) {
    if (types_.count(type.name))
      throw std::runtime_error("pass type '" + type.name + "' is registered twice");
    std::string name = type.name;
    types_.emplace(std::move(name), std::move(type));
  }
  const PassType* find(const std::string& name) const {
    auto it = types_.find(name);
    return it == types_.end() ? nullptr : &it->second;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [name, type] : types_) out.push_back(name);
    return out;
  }

  // Where the registered plugins keep their shaders, in the order they were loaded.
  void addShaderDirectory(std::string directory) {
    shaderDirectories_.push_back(std::move(directory));
  }
  const std::vector<std::string>& shaderDirectories() const { return shaderDirectories_; }

  // A registry holding every built-in pass type.
  static PassRegistry withBuiltins();

 private:
  std::map<std::string, PassType> types_;
  std::vector<std::string> shaderDirectories_;
};

// Built-in passes register with DOFGRAPH_REGISTER_PASS(makeFooPassType) in their own file.
struct BuiltinPassRegistrar {
  explicit BuiltinPassRegistrar(PassType (*make)());
};

#define DOFGRAPH_REGISTER_PASS(make) \
  static const ::dof::BuiltinPassRegistrar dofgraphRegistrar_##make(make)

}  // namespace dof
