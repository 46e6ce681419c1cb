#pragma once
// The graph compiler: validate → order → cull → plan resources. Executing (allocation and
// the passes themselves) is the executor's.
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

#include "graph/graph_file.h"
#include "graph/registry.h"

namespace dof {

struct PassNode {
  std::string name;
  const PassType* type = nullptr;
  ParamValues params;
  std::unique_ptr<Pass> pass;
  std::vector<SlotDecl> slots;
  glm::ivec2 size{0};  // what the pass renders at: the output size times its scale
  bool culled = false;
  int fileIndex = 0;
};

// A connection of the file left out because a --set turned off a slot at one of its ends.
struct DroppedConnection {
  Connection connection;
  std::string why;  // "'PASS' has no input 'SLOT' with its params as set"
  std::string text() const {
    return connection.from.text() + " -> " + connection.to.text() + " (" + why + ")";
  }
};

// One output slot's resource. Inputs refer to the producer's VirtualResource.
struct VirtualResource {
  int producer = 0;  // index into CompiledGraph::passes
  SlotDecl decl;
  int width = 0;  // textures
  int height = 0;
  size_t bytes = 0;  // known before execution, except Dynamic buffers
  int firstUse = 0;  // positions in CompiledGraph::order
  int lastUse = 0;
  bool marked = false;  // a graph output: lives to the end
  int physical = -1;    // index of the backing resource, shared where lifetimes don't overlap

  std::string name(const std::vector<PassNode>& passes) const {
    return passes[producer].name + "." + decl.name;
  }
};

struct CompiledGraph {
  GraphFile file;
  glm::ivec2 size{0};
  std::vector<PassNode> passes;  // in file order
  std::vector<int> order;        // live passes in execution order
  std::vector<VirtualResource> resources;
  int physicalCount = 0;
  // (pass, slot) → resource index, for inputs and outputs alike
  std::vector<std::vector<int>> slotResource;  // [pass][slot index]
  // Connections to or from a slot that a --set turned off (slot_turned_off.h), taken out of
  // file.connections.
  std::vector<DroppedConnection> droppedConnections;

  int findPass(const std::string& name) const;
  int resourceOf(const Endpoint& endpoint) const;  // -1 if none
  int outputResource(size_t i) const { return resourceOf(file.outputs.at(i)); }
};

struct CompileOptions {
  glm::ivec2 size{256, 256};
  int maxTextureSize = 16384;
  // Off, every resource keeps its own memory, so each can be read after the graph ran (tests,
  // the viewer's resource views) at the cost of the memory reuse.
  bool aliasTransients = true;
};

// Throws InputError naming the graph file, the pass and the field for every mistake.
CompiledGraph compileGraph(GraphFile file, const PassRegistry& registry,
                           const CompileOptions& options);

// Graphviz DOT: live passes and their connections, culled passes grey.
std::string toDot(const CompiledGraph& graph);

}  // namespace dof
