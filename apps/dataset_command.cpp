#include "dataset_command.h"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "base/error.h"
#include "base/text.h"
#include "dataset_spec.h"
#include "graph/aovs.h"
#include "graph/renderer.h"
#include "lens/lens_summary.h"
#include "scene/view_settings.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

// The camera each sample renders with, from the spec alone (no GL): the graph's camera block,
// the scene's placement, the sample's values. Checks the graph, each scene and each camera
// before anything is written.
std::vector<Camera> plannedCameras(const DatasetSpec& spec) {
  PassRegistry registry = PassRegistry::withBuiltins();
  GraphFile file = loadGraphFile(spec.graph, spec.overrides, registry);
  compileGraph(file, registry, {spec.size});
  std::vector<Camera> cameras;
  for (size_t i = 0; i < spec.scenes.size(); ++i) {
    const DatasetScene& scene = spec.scenes[i];
    const Scene loaded = loadScene(scene.scene, {scene.cameraIndex});
    GraphFile placed = file;
    for (const auto& o : scene.overrides) applyOverride(placed, o);
    for (const DatasetSample& s : spec.samples) {
      if (s.scene != int(i)) continue;
      GraphFile sampled = placed;
      for (const auto& o : s.cameraOverrides()) applyOverride(sampled, o);
      cameras.push_back(resolveCamera(sampled.camera, loaded, spec.size,
                                      {spec.path + ": sample " + s.folder, "", ""}));
    }
  }
  // In sample order: scenes are planned scene by scene.
  return cameras;
}

void writeManifest(const DatasetSpec& spec, const std::vector<Camera>& cameras,
                   const fs::path& dir) {
  std::ostringstream csv;
  csv << "index,folder,scene,focus_distance_m,f_number,focal_length_mm,aperture_blades\n";
  for (size_t i = 0; i < spec.samples.size(); ++i) {
    const DatasetSample& s = spec.samples[i];
    const Camera& c = cameras[i];
    csv << s.index << "," << s.folder << "," << spec.scenes[size_t(s.scene)].name << ","
        << formatNumber(c.focusDistanceM) << "," << formatNumber(c.fNumber) << ","
        << formatNumber(c.focalLengthMm) << "," << c.apertureBlades << "\n";
  }
  // Every shard writes the same text: whichever renames last, the file is whole.
  const fs::path temp = dir / (".manifest.csv." + std::to_string(::getpid()));
  std::ofstream(temp) << csv.str();
  fs::rename(temp, dir / "manifest.csv");
}

// One scene's graph and AOV graph, compiled once for all its samples.
struct SceneRenderers {
  int scene = -1;
  SceneCache scenes;
  std::unique_ptr<Renderer> main;
  std::unique_ptr<AovRenderer> aovs;
};

void renderSample(const DatasetSpec& spec, const DatasetSample& sample, SceneRenderers& r,
                  const GlContext& context, const fs::path& dir) {
  if (r.scene != sample.scene) {
    const DatasetScene& scene = spec.scenes[size_t(sample.scene)];
    RenderRequest request{.graphPath = spec.graph,
                          .scene = scene.scene,
                          .size = spec.size,
                          .overrides = spec.overrides,
                          .cameraIndex = scene.cameraIndex,
                          .sceneCache = &r.scenes};
    request.overrides.insert(request.overrides.end(), scene.overrides.begin(),
                             scene.overrides.end());
    r.aovs.reset();
    r.main = std::make_unique<Renderer>(request, context);
    if (!spec.aovs.empty()) r.aovs = std::make_unique<AovRenderer>(*r.main, request, context);
    r.scene = sample.scene;
  }
  const std::vector<std::string> camera = sample.cameraOverrides();
  r.main->setCameraOverrides(camera);
  r.main->render(false);
  // Written aside and renamed whole: a folder that exists is a sample done.
  const fs::path temp = dir / (".tmp-" + sample.folder);
  fs::remove_all(temp);
  fs::create_directories(temp);
  writeImage((temp / "image.exr").string(), r.main->output());
  if (r.aovs)
    for (const auto& [name, image] : r.aovs->render(spec.aovs, camera))
      writeImage((temp / (name + ".exr")).string(), image);
  std::ofstream(temp / "lens.json")
      << lensJson(summarizeLens(r.main->camera(), spec.size), r.main->camera()).dump(2) << "\n";
  fs::rename(temp, dir / sample.folder);
}

}  // namespace

int runDataset(const DatasetOptions& options) {
  const DatasetSpec spec =
      parseDatasetSpec(options.spec, std::string(DOFGRAPH_GRAPH_DIR) + "/accumulation.json");
  const glm::ivec2 shard = options.shard.empty() ? glm::ivec2(0, 1) : parseShard(options.shard);
  if (options.outDir.empty()) throw InputError("--out-dir: where the dataset goes is required");
  const std::vector<Camera> cameras = plannedCameras(spec);
  const fs::path dir(options.outDir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out-dir " + options.outDir + ": " + ec.message());
  writeManifest(spec, cameras, dir);
  std::vector<const DatasetSample*> mine;
  int written = 0;
  for (const auto& s : spec.samples) {
    if (s.index % shard.y != shard.x) continue;
    if (fs::exists(dir / s.folder))
      ++written;
    else
      mine.push_back(&s);
  }
  std::cout << "dataset " << spec.name << ": " << spec.samples.size() << " samples, shard "
            << shard.x << "/" << shard.y << " has " << mine.size() + size_t(written) << " ("
            << written << " already written)\n";
  auto context = createHeadlessContext(false, options.device);
  SceneRenderers renderers;
  const auto start = std::chrono::steady_clock::now();
  for (size_t k = 0; k < mine.size(); ++k) {
    renderSample(spec, *mine[k], renderers, *context, dir);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "[" << k + 1 << "/" << mine.size() << "] " << mine[k]->folder << "  " << std::fixed
              << std::setprecision(1) << seconds / double(k + 1) << " s a sample, "
              << seconds / double(k + 1) * double(mine.size() - k - 1) << " s left" << std::endl;
  }
  return 0;
}

}  // namespace dof
