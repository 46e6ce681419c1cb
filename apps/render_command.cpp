#include "render_command.h"

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "base/text.h"
#include "graph/aovs.h"
#include "lens/lens_summary.h"
#include "memory_check.h"
#include "shot_command.h"

namespace dof {
namespace {

// Each pass' time and the memory its outputs and internal slots hold, its stages under it.
void printStatistics(Renderer& renderer, const MemoryEstimate& estimate) {
  const GraphExecutor& executor = renderer.executor();
  std::map<std::string, PassMemory> memory;
  for (const PassMemory& m : executor.passMemory()) memory[m.pass] = m;
  auto mib = [](size_t bytes) { return double(bytes) / 1048576.0; };
  double total = 0.0;
  std::cout << "pass timings (ms) and memory (MiB: outputs + internal):\n";
  for (const auto& t : executor.timings()) {
    std::cout << "  " << std::left << std::setw(28) << (t.stage.empty() ? t.pass : "  " + t.name())
              << std::right << std::fixed << std::setprecision(3) << std::setw(10)
              << t.milliseconds;
    if (t.stage.empty()) {
      const PassMemory& m = memory[t.pass];
      std::cout << std::setprecision(2) << std::setw(10) << mib(m.outputBytes) << " + "
                << mib(m.internalBytes);
      total += t.milliseconds;
    }
    std::cout << "\n";
  }
  std::cout << "  " << std::left << std::setw(28) << "total" << std::right << std::setprecision(3)
            << std::setw(10) << total << "\n";
  const MemoryReport m = executor.memory();
  std::cout << std::setprecision(2) << "memory: " << mib(m.allocatedBytes) << " MiB in "
            << m.objects << " GL objects for " << m.resources << " resources, "
            << mib(m.internalBytes) << " MiB of it internal to passes (" << mib(m.withoutReuseBytes)
            << " MiB without reuse)\n";
  std::cout << "  estimated before the frame: " << describeEstimate(estimate, 2) << "\n";
  for (const auto& r : executor.reports())
    std::cout << "  " << r.pass << "." << r.key << " = " << formatNumber(r.value) << "\n";
}

// Every resource: what it is, how large, which GL object backs it (shared where the numbers
// repeat), or that the frame never made it.
void printResources(Renderer& renderer) {
  const CompiledGraph& graph = renderer.graph();
  std::cout << "resources (MiB, object):\n";
  for (size_t i = 0; i < graph.resources.size(); ++i) {
    const VirtualResource& r = graph.resources[i];
    std::cout << "  " << std::left << std::setw(28) << r.name(graph.passes) << std::setw(15)
              << (r.decl.kind == ResourceKind::Texture2D ? formatName(r.decl.allocationFormat())
                                                         : kindName(r.decl.kind));
    if (!renderer.executor().created(int(i))) {
      std::cout << "not made\n";
      continue;
    }
    const Resource& object = renderer.executor().resource(int(i));
    std::ostringstream extent;
    if (object.kind == ResourceKind::Texture2D) extent << object.width << "x" << object.height;
    std::cout << std::setw(11) << extent.str() << std::right << std::fixed << std::setprecision(2)
              << std::setw(9) << double(object.bytes) / 1048576.0 << "  #" << r.physical << "\n";
  }
}

void writeLensJson(const std::string& path, const Renderer& renderer, glm::ivec2 size) {
  const std::string temp = path + ".part";
  {
    std::ofstream file(temp);
    if (!file) throw InputError("--lens-json " + path + ": cannot write");
    file << lensJson(summarizeLens(renderer.camera(), size), renderer.camera()).dump(2) << "\n";
    if (!file) throw InputError("--lens-json " + path + ": cannot write");
  }
  std::filesystem::rename(temp, path);
}

}  // namespace

std::string aovPath(const std::string& out, const std::string& name) {
  const std::filesystem::path p(out);
  return (p.parent_path() / (p.stem().string() + "." + name + ".exr")).string();
}

int runRender(const RenderRequest& request, const RenderOptions& options) {
  if (!options.frames.empty() && options.shot.empty())
    throw InputError("--frames " + options.frames + ": a frame range is a shot's (--shot)");
  if (!options.shot.empty()) {
    if (!options.aovs.empty() || !options.lensJson.empty() || options.timings)
      throw InputError("--shot: --aov, --lens-json and --timings are a single frame's");
    return runShot(
        request, {options.shot, options.out, options.frames, options.device, options.maxMemoryMib});
  }
  // Every output named and checked before anything renders (the AOVs' are .exr by their
  // making): nothing half-written.
  checkOutputPath(options.out);
  const std::vector<std::string> aovs =
      options.aovs.empty() ? std::vector<std::string>{} : parseAovList(options.aovs, "--aov");
  if (!options.lensJson.empty() && std::filesystem::path(options.lensJson).extension() != ".json")
    throw InputError("--lens-json " + options.lensJson + ": the file must end in .json");
  auto context = createHeadlessContext(options.verbose, options.device);
  SceneCache scenes;
  RenderRequest cached = request;
  cached.sceneCache = &scenes;
  Renderer renderer(cached, *context);
  const MemoryEstimate estimate = renderer.executor().estimate();
  checkMemoryEstimate(estimate, request.size, options.maxMemoryMib, context->info());
  if (options.verbose) std::cout << describeScene(renderer.scene());
  std::map<std::string, ImageF> buffers;
  if (!aovs.empty()) buffers = AovRenderer(renderer, cached, *context).render(aovs);
  renderer.render(options.timings);
  const ImageF image = renderer.output();
  writeImage(options.out, image);
  std::cout << "wrote " << options.out << " (" << image.width << "x" << image.height << ")\n";
  for (const auto& name : aovs) {
    writeImage(aovPath(options.out, name), buffers.at(name));
    std::cout << "wrote " << aovPath(options.out, name) << "\n";
  }
  if (!options.lensJson.empty()) {
    writeLensJson(options.lensJson, renderer, request.size);
    std::cout << "wrote " << options.lensJson << "\n";
  }
  if (options.timings) {
    std::cout << "GL_RENDERER: " << context->info().renderer << "\n";
    if (context->info().eglDevice >= 0)
      std::cout << "EGL device: " << context->info().eglDevice << "\n";
    printStatistics(renderer, estimate);
    if (options.verbose) printResources(renderer);
  }
  return 0;
}

}  // namespace dof
