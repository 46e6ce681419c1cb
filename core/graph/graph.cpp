#include "graph/graph.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>

#include "base/text.h"
#include "graph/slot_turned_off.h"

namespace dof {
namespace {

std::vector<std::string> slotNames(const PassNode& node, SlotDir dir) {
  std::vector<std::string> names;
  for (const auto& s : node.slots)
    if (s.dir == dir) names.push_back(s.name);
  return names;
}

class GraphCompiler {
 public:
  GraphCompiler(GraphFile file, const PassRegistry& registry, const CompileOptions& options)
      : registry_(registry), options_(options) {
    graph_.file = std::move(file);
    graph_.size = options.size;
  }

  CompiledGraph run() {
    validate();
    orderPasses();
    cull();
    planResources();
    return std::move(graph_);
  }

 private:
  Where where() const { return graph_.file.where(); }

  // ---- validate: types, params, slots, connections, outputs, sizes
  void validate() {
    const auto& size = options_.size;
    if (size.x <= 0 || size.y <= 0 || size.x > options_.maxTextureSize ||
        size.y > options_.maxTextureSize)
      fail(where().withField("size"),
           std::to_string(size.x) + "x" + std::to_string(size.y) + " is outside 1.." +
               std::to_string(options_.maxTextureSize) + " (GL_MAX_TEXTURE_SIZE) per side");
    int index = 0;
    for (const auto& spec : graph_.file.passes) {
      const Where at = where().withPass(spec.name);
      PassNode node;
      node.name = spec.name;
      node.fileIndex = index++;
      node.type = registry_.find(spec.type);
      if (!node.type)
        fail(at.withField("type"),
             "unknown pass type '" + spec.type + "'" + suggestion(spec.type, registry_.names()));
      node.params = checkParams(node.type->params, spec.params, at);
      try {
        node.pass = node.type->create(node.params);
      } catch (const InputError& e) {
        fail(at, e.what());
      }
      node.slots = node.pass->slots();
      node.size = TextureSize::ofOutput(spec.scale).extent(options_.size);
      if (node.size.x < 1 || node.size.y < 1 || node.size.x > options_.maxTextureSize ||
          node.size.y > options_.maxTextureSize)
        fail(at.withField("scale"), "renders at " + std::to_string(node.size.x) + "x" +
                                        std::to_string(node.size.y) + ", outside 1.." +
                                        std::to_string(options_.maxTextureSize));
      graph_.passes.push_back(std::move(node));
    }
    graph_.slotResource.resize(graph_.passes.size());
    inputSource_.resize(graph_.passes.size());
    for (size_t p = 0; p < graph_.passes.size(); ++p) {
      graph_.slotResource[p].assign(graph_.passes[p].slots.size(), -1);
      inputSource_[p].assign(graph_.passes[p].slots.size(), {-1, -1});
    }
    // What a --set left out is no connection of the compiled graph (toDot draws none of it).
    std::vector<Connection> kept;
    for (size_t i = 0; i < graph_.file.connections.size(); ++i)
      if (!leftOutBySet(graph_.file.connections[i])) {
        validateConnection(i);
        kept.push_back(graph_.file.connections[i]);
      }
    graph_.file.connections = std::move(kept);
    for (size_t p = 0; p < graph_.passes.size(); ++p) {
      const auto& node = graph_.passes[p];
      for (size_t s = 0; s < node.slots.size(); ++s)
        if (node.slots[s].dir == SlotDir::Input && inputSource_[p][s].first < 0)
          fail(where().withPass(node.name).withField(node.slots[s].name),
               "input is not connected" + whyLeftOut({node.name, node.slots[s].name}) +
                   " (connect it with {\"from\": \"PASS.SLOT\", \"to\": \"" + node.name + "." +
                   node.slots[s].name + "\"})");
    }
    for (const auto& out : graph_.file.outputs) {
      const Where at = where().withField("outputs");
      const int p = graph_.findPass(out.pass);
      if (p < 0) fail(at, "'" + out.text() + "': no pass named '" + out.pass + "'");
      const int s = slotIndex(graph_.passes[p].slots, out.slot, SlotDir::Output);
      if (s < 0 && slotIndex(graph_.passes[p].slots, out.slot, SlotDir::Internal) >= 0)
        fail(at, "'" + out.text() + "' is internal to pass '" + out.pass +
                     "' (its scratch while it runs), not an output");
      if (s < 0)
        fail(at, "'" + out.text() + "': pass '" + out.pass + "' has no output '" + out.slot + "'" +
                     suggestion(out.slot, slotNames(graph_.passes[p], SlotDir::Output)));
      const ResourceKind kind = graph_.passes[p].slots[s].kind;
      if (kind != ResourceKind::Texture2D)
        fail(at, "'" + out.text() + "' is a " + kindName(kind) +
                     "; a graph output is an image (a 2D texture)");
    }
  }

  // Where a --set left out the connection into `input`, that connection and why.
  std::string whyLeftOut(const Endpoint& input) const {
    for (const auto& d : graph_.droppedConnections)
      if (d.connection.to.text() == input.text())
        return ": " + d.connection.from.text() + " left out, " + d.why;
    return "";
  }

  // Whether connection `c` is left out: a --set turned off the slot at one of its ends (then
  // recorded in droppedConnections, with why).
  bool leftOutBySet(const Connection& c) {
    for (const auto& [e, dir] : {std::pair{c.from, SlotDir::Output}, {c.to, SlotDir::Input}}) {
      const int p = graph_.findPass(e.pass);
      if (p < 0) continue;
      const PassNode& node = graph_.passes[p];
      if (!slotTurnedOffBySet(*node.type, graph_.file.passes[node.fileIndex], node.slots, e.slot,
                              dir))
        continue;
      graph_.droppedConnections.push_back({c, "'" + e.pass + "' has no " +
                                                  (dir == SlotDir::Input ? "input" : "output") +
                                                  " '" + e.slot + "' with its params as set"});
      return true;
    }
    return false;
  }

  void validateConnection(size_t i) {
    const auto& c = graph_.file.connections[i];
    const Where at = where().withField("connections[" + std::to_string(i) + "]");
    auto endpoint = [&](const Endpoint& e, SlotDir dir, const char* role) {
      const int p = graph_.findPass(e.pass);
      if (p < 0) {
        std::vector<std::string> names;
        for (const auto& n : graph_.passes) names.push_back(n.name);
        fail(at, std::string(role) + " '" + e.text() + "': no pass named '" + e.pass + "'" +
                     suggestion(e.pass, names));
      }
      const int s = slotIndex(graph_.passes[p].slots, e.slot, dir);
      if (s < 0 && slotIndex(graph_.passes[p].slots, e.slot, SlotDir::Internal) >= 0)
        fail(at.withPass(e.pass), std::string(role) + " '" + e.text() + "': '" + e.slot +
                                      "' is internal to the pass, not an input or output");
      if (s < 0)
        fail(at.withPass(e.pass), std::string(role) + " '" + e.text() + "': no " +
                                      (dir == SlotDir::Input ? "input" : "output") + " slot '" +
                                      e.slot + "'" +
                                      suggestion(e.slot, slotNames(graph_.passes[p], dir)));
      return std::pair{p, s};
    };
    const auto [fp, fs] = endpoint(c.from, SlotDir::Output, "from");
    const auto [tp, ts] = endpoint(c.to, SlotDir::Input, "to");
    const SlotDecl& out = graph_.passes[fp].slots[fs];
    const SlotDecl& in = graph_.passes[tp].slots[ts];
    const Where inAt = where().withPass(c.to.pass).withField(c.to.slot);
    if (inputSource_[tp][ts].first >= 0) fail(inAt, "input is connected twice");
    if (out.kind != in.kind)
      fail(inAt, std::string("expects a ") + kindName(in.kind) + " but '" + c.from.text() +
                     "' is a " + kindName(out.kind));
    if (in.format != Format::Any && out.format != in.format)
      fail(inAt, std::string("expects format ") + formatName(in.format) + " but '" + c.from.text() +
                     "' is " + formatName(out.format));
    inputSource_[tp][ts] = {fp, fs};
  }

  // ---- order: dependencies first, file order among equals; a cycle is named.
  void orderPasses() {
    const size_t n = graph_.passes.size();
    std::vector<std::vector<int>> consumers(n);
    std::vector<int> pending(n, 0);
    for (size_t p = 0; p < n; ++p)
      for (const auto& [src, slot] : inputSource_[p])
        if (src >= 0) {
          consumers[src].push_back(static_cast<int>(p));
          ++pending[p];
        }
    std::priority_queue<int, std::vector<int>, std::greater<int>> ready;
    for (size_t p = 0; p < n; ++p)
      if (pending[p] == 0) ready.push(static_cast<int>(p));
    std::vector<int> order;
    while (!ready.empty()) {
      const int p = ready.top();
      ready.pop();
      order.push_back(p);
      for (int c : consumers[p])
        if (--pending[c] == 0) ready.push(c);
    }
    if (order.size() != n)
      fail(where().withField("connections"), "cycle: " + describeCycle(pending));
    topological_ = order;
  }

  std::string describeCycle(const std::vector<int>& pending) const {
    // Walk producers from a pass still pending until one repeats.
    int p = 0;
    while (pending[p] == 0) ++p;
    std::vector<int> path;
    std::vector<int> seenAt(graph_.passes.size(), -1);
    while (seenAt[p] < 0) {
      seenAt[p] = static_cast<int>(path.size());
      path.push_back(p);
      for (const auto& [src, slot] : inputSource_[p])
        if (src >= 0 && pending[src] > 0) {
          p = src;
          break;
        }
    }
    std::vector<std::string> names;
    for (size_t i = path.size(); i-- > static_cast<size_t>(seenAt[p]);)
      names.push_back(graph_.passes[path[i]].name);
    names.push_back(graph_.passes[path.back()].name);
    return join(names, " -> ");
  }

  // ---- cull: keep only what a marked output needs.
  void cull() {
    std::vector<bool> needed(graph_.passes.size(), false);
    std::vector<int> stack;
    for (const auto& out : graph_.file.outputs) stack.push_back(graph_.findPass(out.pass));
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      if (needed[p]) continue;
      needed[p] = true;
      for (const auto& [src, slot] : inputSource_[p])
        if (src >= 0) stack.push_back(src);
    }
    for (size_t p = 0; p < graph_.passes.size(); ++p) graph_.passes[p].culled = !needed[p];
    for (int p : topological_)
      if (needed[p]) graph_.order.push_back(p);
  }

  // ---- plan: one virtual resource per live output and internal slot, its lifetime (an
  // internal one's is its pass alone), and aliasing of transient ones whose lifetimes do not
  // overlap.
  void planResources() {
    std::vector<int> position(graph_.passes.size(), -1);
    for (size_t i = 0; i < graph_.order.size(); ++i)
      position[graph_.order[i]] = static_cast<int>(i);
    for (int p : graph_.order) {
      const auto& node = graph_.passes[p];
      for (size_t s = 0; s < node.slots.size(); ++s) {
        const SlotDecl& decl = node.slots[s];
        if (decl.dir == SlotDir::Input) continue;
        VirtualResource r;
        r.producer = p;
        r.decl = decl;
        sizeResource(r, node);
        r.firstUse = r.lastUse = position[p];
        for (const auto& out : graph_.file.outputs)
          if (out.pass == node.name && out.slot == decl.name) r.marked = true;
        graph_.slotResource[p][s] = static_cast<int>(graph_.resources.size());
        graph_.resources.push_back(r);
      }
    }
    for (int p : graph_.order)
      for (size_t s = 0; s < inputSource_[p].size(); ++s) {
        const auto [src, slot] = inputSource_[p][s];
        if (src < 0) continue;
        const int r = graph_.slotResource[src][slot];
        checkInputSize(p, s, graph_.resources[r]);
        graph_.slotResource[p][s] = r;
        graph_.resources[r].lastUse = std::max(graph_.resources[r].lastUse, position[p]);
      }
    const int end = static_cast<int>(graph_.order.size());
    struct Physical {
      const VirtualResource* sample;
      int busyUntil;
    };
    std::vector<Physical> physical;
    for (auto& r : graph_.resources) {
      if (r.marked) r.lastUse = end;
      for (size_t i = 0; shareable(r) && i < physical.size(); ++i) {
        const VirtualResource& o = *physical[i].sample;
        const bool planned =
            !r.decl.sizedAtRun() && !o.decl.sizedAtRun() && o.decl.kind == r.decl.kind &&
            viewCompatible(o.decl.allocationFormat(), r.decl.allocationFormat()) &&
            o.width == r.width && o.height == r.height && o.decl.mipLevels == r.decl.mipLevels &&
            o.decl.samples == r.decl.samples && o.bytes == r.bytes;
        // Buffers sized as they run, each before every use, share whatever their sizes.
        const bool sizedEachRun = r.decl.sharesAtRun() && o.decl.sharesAtRun();
        if (physical[i].busyUntil < r.firstUse && (planned || sizedEachRun)) {
          r.physical = static_cast<int>(i);
          physical[i].busyUntil = r.lastUse;
          break;
        }
      }
      if (r.physical < 0) {
        r.physical = static_cast<int>(physical.size());
        physical.push_back({&r, r.lastUse});
      }
    }
    graph_.physicalCount = static_cast<int>(physical.size());
  }

  // Sized before the run: a format, a texture size or a buffer size the pass picks while it runs
  // keeps its own object.
  bool shareable(const VirtualResource& r) const {
    return options_.aliasTransients && !r.decl.formatChosenAtRun &&
           (!r.decl.sizedAtRun() || r.decl.sharesAtRun());
  }

  // An image-sized texture input is the size its pass renders at, unless the slot takes any
  // size (a resolve pass filtering a supersampled image down). Tables of a size of their own
  // (the PSF's) go anywhere.
  void checkInputSize(int p, size_t s, const VirtualResource& r) const {
    const PassNode& node = graph_.passes[p];
    const SlotDecl& in = node.slots[s];
    if (in.kind != ResourceKind::Texture2D || in.anySize || !r.decl.textureSize.relative()) return;
    const glm::ivec2 expected = in.textureSize.extent(node.size);
    if (r.width != expected.x || r.height != expected.y)
      fail(where().withPass(node.name).withField(in.name),
           "'" + r.name(graph_.passes) + "' is " + std::to_string(r.width) + "x" +
               std::to_string(r.height) + " but this pass renders at " +
               std::to_string(expected.x) + "x" + std::to_string(expected.y) +
               ": give both passes the same scale, or filter it with a resolve pass");
  }

  void sizeResource(VirtualResource& r, const PassNode& node) const {
    const Where at = where().withPass(node.name).withField(r.decl.name);
    const auto& d = r.decl;
    if (d.kind == ResourceKind::Texture2D) {
      if (d.format == Format::Any && !d.formatChosenAtRun)
        fail(at, "an output texture needs a concrete format");
      if (d.textureSize.rule == TextureSize::Rule::AtRun) return;  // the pass sizes it
      const glm::ivec2 extent = d.textureSize.extent(node.size);
      r.width = extent.x;
      r.height = extent.y;
      if (r.width < 1 || r.height < 1 || r.width > options_.maxTextureSize ||
          r.height > options_.maxTextureSize)
        fail(at, "texture size " + std::to_string(r.width) + "x" + std::to_string(r.height) +
                     " is outside 1.." + std::to_string(options_.maxTextureSize));
      r.bytes = textureBytes(d.allocationFormat(), r.width, r.height, d.mipLevels, d.samples);
    } else {
      r.bytes = d.bufferSize.bytesFor(node.size);
    }
  }

  CompiledGraph graph_;
  const PassRegistry& registry_;
  CompileOptions options_;
  std::vector<std::vector<std::pair<int, int>>> inputSource_;  // [pass][slot] → (pass, slot)
  std::vector<int> topological_;
};

}  // namespace

int CompiledGraph::findPass(const std::string& name) const {
  for (size_t i = 0; i < passes.size(); ++i)
    if (passes[i].name == name) return static_cast<int>(i);
  return -1;
}

int CompiledGraph::resourceOf(const Endpoint& endpoint) const {
  const int p = findPass(endpoint.pass);
  if (p < 0) return -1;
  for (size_t s = 0; s < passes[p].slots.size(); ++s)
    if (passes[p].slots[s].name == endpoint.slot) return slotResource[p][s];
  return -1;
}

CompiledGraph compileGraph(GraphFile file, const PassRegistry& registry,
                           const CompileOptions& options) {
  return GraphCompiler(std::move(file), registry, options).run();
}

}  // namespace dof
