#include "graph/registry.h"

namespace dof {
namespace {
std::vector<PassType (*)()>& builtinMakers() {
  static std::vector<PassType (*)()> makers;
  return makers;
}
}  // namespace

BuiltinPassRegistrar::BuiltinPassRegistrar(PassType (*make)()) {
  builtinMakers().push_back(make);
}

PassRegistry PassRegistry::withBuiltins() {
  PassRegistry registry;
  for (auto make : builtinMakers()) registry.add(make());
  return registry;
}

}  // namespace dof
