// dofgraph: render, validate and inspect render-graph files from the command line.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "base/error.h"
#include "base/text.h"
#include "bench.h"
#include "cli_support.h"
#include "dataset_command.h"
#include "device_info.h"
#include "graph/renderer.h"
#include "image/metrics.h"
#include "render_command.h"
#include "viewer/controls.h"
#include "viewer/viewer.h"

namespace dof {
namespace {

void addGraphOptions(CLI::App& cmd, RenderRequest& request) {
  cmd.add_option("GRAPH", request.graphPath, "graph file (JSON)")->required();
  cmd.add_option("--set", request.overrides,
                 "PASS.PARAM=VALUE, camera.FIELD=VALUE or background.FIELD=VALUE; VALUE is JSON "
                 "where it parses (camera.position=[0,1,5]), a string otherwise")
      ->take_all();
}

// The scene, size and camera options `render` and `view` share.
void addSceneOptions(CLI::App& cmd, std::string& scene, std::string& sizeText,
                     RenderRequest& request) {
  cmd.add_option("--scene", scene,
                 "FILE.gltf|FILE.glb|builtin:NAME (" + join(builtinSceneNames(), ", ") + ")");
  cmd.add_option("--size", sizeText, "output size WxH")->capture_default_str();
  cmd.add_option("--camera-index", request.cameraIndex, "which glTF camera to use");
}

std::string indented(const std::string& lines) {
  std::istringstream in(lines);
  std::string out;
  for (std::string line; std::getline(in, line);) out += "  " + line + "\n";
  return out;
}

CompiledGraph compileWithoutGl(const RenderRequest& request, PassRegistry& registry) {
  GraphFile file = loadGraphFile(request.graphPath, request.overrides, registry);
  return compileGraph(std::move(file), registry, {request.size});
}

int validate(const RenderRequest& request) {
  PassRegistry registry = PassRegistry::withBuiltins();
  const CompiledGraph graph = compileWithoutGl(request, registry);
  std::cout << request.graphPath << ": ok (" << graph.passes.size() << " passes, "
            << graph.order.size() << " live, " << graph.resources.size() << " resources in "
            << graph.physicalCount << " allocations)\n";
  for (const DroppedConnection& dropped : graph.droppedConnections)
    std::cout << "  connection left out: " << dropped.text() << "\n";
  return 0;
}

int dot(const RenderRequest& request) {
  PassRegistry registry = PassRegistry::withBuiltins();
  std::cout << toDot(compileWithoutGl(request, registry));
  return 0;
}

}  // namespace
}  // namespace dof

int main(int argc, char** argv) {
  using namespace dof;
  CLI::App app{"dofgraph: a depth-of-field renderer built as a plugin render graph"};
  app.require_subcommand(1);
  RenderRequest request;
  std::string sizeText = "512x512", scene;
  RenderOptions renderOptions;

  auto* render = app.add_subcommand("render", "render a graph file to an image");
  addGraphOptions(*render, request);
  addSceneOptions(*render, scene, sizeText, request);
  render
      ->add_option("--out", renderOptions.out,
                   "output image: .png (sRGB 8-bit), .exr or .pfm (linear float)")
      ->required();
  render->add_flag("--timings", renderOptions.timings,
                   "GL_RENDERER and its EGL device, per-pass times, memory and pass statistics");
  render->add_option("--aov", renderOptions.aovs,
                     "also write these buffers beside --out as OUT.NAME.exr: allfocus, depth "
                     "(metres, +inf for the sky), coc (signed, pixels), disparity (1/m), "
                     "comma-separated");
  render->add_option("--shot", renderOptions.shot,
                     "render every frame of this shot file (shots/*.json) with one compiled "
                     "graph: --out a pattern (name_%04d.png) or a .mp4 / .webm video (ffmpeg)");
  render->add_option("--frames", renderOptions.frames,
                     "with --shot, frames A to B - 1 only (A:B, counted from 0)");
  render
      ->add_option("--max-memory-mib", renderOptions.maxMemoryMib,
                   "refuse, before anything is made, a frame whose memory estimate passes this "
                   "(the GL's free memory is checked too, where it reports it)")
      ->check(CLI::PositiveNumber);
  render->add_option("--lens-json", renderOptions.lensJson,
                     "also write the lens and camera as rendered to this JSON file");
  render
      ->add_option("--device", renderOptions.device,
                   "EGL device to render on (dofgraph info lists them; else "
                   "DOFGRAPH_EGL_DEVICE, else a GPU's before a software one)")
      ->check(CLI::NonNegativeNumber);
  render->add_flag("--verbose", renderOptions.verbose,
                   "print what the scene holds, GL_RENDERER, GL_VERSION and GL debug messages");

  auto* viewCmd = app.add_subcommand(
      "view", "show a graph file live in a window, following edits to it and its shaders");
  viewer::ViewOptions viewOptions;
  addGraphOptions(*viewCmd, request);
  addSceneOptions(*viewCmd, scene, sizeText, request);
  viewCmd->add_option("--frames", viewOptions.frames, "stop after N frames (0: when closed)")
      ->check(CLI::NonNegativeNumber);
  viewCmd->add_option("--screenshot", viewOptions.screenshot,
                      "at the end, save the window's pixels to this .png");
  viewCmd->add_option("--events", viewOptions.eventsPath,
                      "replay the input events in this file (see the README)");
  viewCmd
      ->add_option("--preview-ms", viewOptions.previewMs,
                   "while a drag is held, render at half size if a full run took longer (ms; "
                   "negative: never)")
      ->capture_default_str();
  viewCmd->add_flag("--verbose", viewOptions.verbose, "print GL_RENDERER and GL debug messages");
  viewCmd->add_option("--shot", viewOptions.shotPath,
                      "play this shot file: space pauses, left and right step a frame");
  viewCmd->footer("controls:\n" + indented(viewer::controlsHelp()));

  auto* validateCmd = app.add_subcommand("validate", "check a graph file without rendering");
  addGraphOptions(*validateCmd, request);
  auto* dotCmd =
      app.add_subcommand("dot", "print the compiled graph as Graphviz DOT (culled passes grey)");
  addGraphOptions(*dotCmd, request);
  auto* passesCmd = app.add_subcommand("passes", "list pass types, their parameters and slots");
  std::vector<std::string> pluginPaths;
  passesCmd->add_option("--plugin", pluginPaths, "also list the passes of these plugins");
  auto* compareCmd = app.add_subcommand("compare", "PSNR, SSIM, mean and max error of B against A");
  std::string imageA, imageB, heatmap;
  bool linear = false;
  compareCmd->add_option("A", imageA, "reference image (.png, .exr, .pfm, .hdr)")->required();
  compareCmd->add_option("B", imageB, "image to measure")->required();
  compareCmd->add_option("--heatmap", heatmap, "write |A − B| in false colour to this PNG");
  compareCmd->add_flag("--linear", linear, "compare linear values instead of sRGB-encoded ones");
  auto* benchCmd =
      app.add_subcommand("bench", "time every configuration of a bench file against a reference");
  BenchOptions benchOptions;
  benchCmd->add_option("BENCHFILE", benchOptions.benchFile, "bench file (JSON)")->required();
  benchCmd->add_option("--out-dir", benchOptions.outDir,
                       "where the CSV, table and plots go (out/bench/NAME)");
  benchCmd->add_option("--cache", benchOptions.cacheDir,
                       "where references are cached (out/bench-cache)");
  benchCmd->add_option("--device", benchOptions.device, "EGL device to run on (as render's)")
      ->check(CLI::NonNegativeNumber);
  auto* datasetCmd = app.add_subcommand(
      "dataset", "render a dataset spec's samples, each a folder with its AOVs and lens");
  DatasetOptions datasetOptions;
  datasetCmd->add_option("SPEC", datasetOptions.spec, "dataset spec (JSON)")->required();
  datasetCmd->add_option("--out-dir", datasetOptions.outDir, "where the samples go")->required();
  datasetCmd->add_option("--shard", datasetOptions.shard,
                         "I/N: only the samples whose index mod N is I (0 <= I < N)");
  datasetCmd->add_option("--device", datasetOptions.device, "EGL device to run on (as render's)")
      ->check(CLI::NonNegativeNumber);
  auto* infoCmd = app.add_subcommand(
      "info", "list the EGL devices, each one's GL_RENDERER, and the one a render takes");
  auto* lensCmd = app.add_subcommand("lens", "print the lens math for a camera");
  LensOptions lensOptions;
  addLensOptions(*lensCmd, lensOptions);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "dofgraph: " << e.what() << "\n(run 'dofgraph --help' for usage)\n";
    return 2;
  }

  try {
    if (!scene.empty()) request.scene = scene;
    if (*render || *viewCmd || *validateCmd || *dotCmd) request.size = parseSize(sizeText);
    if (*render) return runRender(request, renderOptions);
    if (*infoCmd) return printDeviceInfo();
    if (*viewCmd) {
      viewOptions.request = request;
      return viewer::runViewer(viewOptions);
    }
    if (*validateCmd) return validate(request);
    if (*dotCmd) return dot(request);
    if (*passesCmd) return listPasses(pluginPaths);
    if (*lensCmd) return printLens(lensOptions);
    if (*benchCmd) return runBench(benchOptions);
    if (*datasetCmd) return runDataset(datasetOptions);
    if (*compareCmd) {
      const ImageF a = readImage(imageA), b = readImage(imageB);
      if (!heatmap.empty()) checkOutputPath(heatmap);
      std::cout << formatMetrics(compareImages(a, b, linear)) << "\n";
      if (!heatmap.empty()) writeImage(heatmap, errorHeatmap(a, b, linear));
      return 0;
    }
  } catch (const InputError& e) {
    std::cerr << "dofgraph: " << e.what() << "\n";
    return 2;
  } catch (const viewer::NoDisplayError& e) {
    std::cerr << "dofgraph: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "dofgraph: internal error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
