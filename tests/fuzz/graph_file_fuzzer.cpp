// libFuzzer target: a graph file through the parser, --set overrides and the compiler's
// validation, against every built-in pass type. A mistake must come back as an InputError;
// anything else (a crash, a sanitizer report, another exception) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "base/error.h"
#include "graph/graph.h"
#include "graph/graph_file.h"
#include "graph/registry.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dof::PassRegistry registry = dof::PassRegistry::withBuiltins();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    dof::GraphFile file = dof::parseGraphText(text, "fuzz.json");
    // The same bytes, read as an override, exercise --set too.
    if (!file.passes.empty())
      dof::applyOverride(file, file.passes.front().name + "." + text.substr(0, 64));
    dof::compileGraph(std::move(file), registry, {{64, 48}, 16384, true});
  } catch (const dof::InputError&) {
  }
  return 0;
}
