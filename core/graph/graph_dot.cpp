#include <sstream>

#include "graph/graph.h"

namespace dof {

std::string toDot(const CompiledGraph& graph) {
  std::ostringstream dot;
  dot << "digraph \"" << graph.file.name
      << "\" {\n  rankdir=LR;\n  node [shape=box, style=filled];\n";
  for (const auto& node : graph.passes) {
    dot << "  \"" << node.name << "\" [label=\"" << node.name << "\\n(" << node.type->name << ")\"";
    if (node.culled)
      dot << ", fillcolor=\"#dddddd\", fontcolor=\"#888888\", color=\"#aaaaaa\", "
             "tooltip=\"culled\"";
    else
      dot << ", fillcolor=\"#cfe2ff\"";
    dot << "];\n";
  }
  for (const auto& c : graph.file.connections) {
    const int to = graph.findPass(c.to.pass);
    dot << "  \"" << c.from.pass << "\" -> \"" << c.to.pass << "\" [label=\"" << c.from.slot
        << " → " << c.to.slot << "\"";
    if (graph.passes[to].culled) dot << ", color=\"#aaaaaa\", fontcolor=\"#888888\"";
    dot << "];\n";
  }
  for (const auto& out : graph.file.outputs) {
    dot << "  \"out:" << out.text() << "\" [shape=ellipse, fillcolor=\"#d1e7dd\", label=\""
        << out.text() << "\"];\n  \"" << out.pass << "\" -> \"out:" << out.text() << "\";\n";
  }
  dot << "}\n";
  return dot.str();
}

}  // namespace dof
