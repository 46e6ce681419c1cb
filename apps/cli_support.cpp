#include "cli_support.h"

#include <iomanip>
#include <iostream>
#include <regex>

#include "base/error.h"
#include "base/text.h"
#include "graph/plugin_loader.h"
#include "graph/renderer.h"
#include "lens/lens_summary.h"

namespace dof {

glm::ivec2 parseSize(const std::string& text) {
  static const std::regex form(R"((\d{1,6})x(\d{1,6}))");
  std::smatch m;
  if (!std::regex_match(text, m, form))
    throw InputError("--size " + text + ": expected WxH, such as 512x512");
  const glm::ivec2 size(std::stoi(m[1].str()), std::stoi(m[2].str()));
  if (size.x < 1 || size.y < 1) throw InputError("--size " + text + ": a size of zero");
  return size;
}

namespace {

const char* dirName(SlotDir dir) {
  switch (dir) {
    case SlotDir::Input:
      return "in  ";
    case SlotDir::Output:
      return "out ";
    case SlotDir::Internal:
      return "int ";
  }
  return "?";
}

std::string textureSizeText(const SlotDecl& s) {
  std::ostringstream text;
  switch (s.textureSize.rule) {
    case TextureSize::Rule::Relative:
      text << " @" << formatNumber(s.textureSize.scale) << "x output";
      break;
    case TextureSize::Rule::Absolute:
      text << " " << s.textureSize.width << "x" << s.textureSize.height;
      break;
    case TextureSize::Rule::Tiles:
      text << " a texel per " << s.textureSize.tilePx << " px tile";
      break;
    case TextureSize::Rule::AtRun:
      text << " sized while running";
      break;
  }
  if (s.mipLevels != 1)
    text << (s.mipLevels == 0 ? ", mip chain" : ", " + std::to_string(s.mipLevels) + " levels");
  if (s.samples > 1) text << ", " << s.samples << " samples";
  return text.str();
}

std::string slotLine(const SlotDecl& s) {
  std::ostringstream line;
  line << dirName(s.dir) << std::left << std::setw(18) << s.name << kindName(s.kind);
  if (s.kind == ResourceKind::Texture2D) line << " " << formatName(s.format);
  const bool made = s.dir != SlotDir::Input;
  if (made && s.kind == ResourceKind::Texture2D) line << textureSizeText(s);
  if (made && s.kind == ResourceKind::Buffer) {
    switch (s.bufferSize.rule) {
      case BufferSize::Rule::Fixed:
        line << " " << s.bufferSize.bytes << " B";
        break;
      case BufferSize::Rule::PerPixel:
        line << " " << s.bufferSize.bytes << " B/pixel";
        break;
      case BufferSize::Rule::Dynamic:
        line << " sized while running";
        break;
    }
  }
  line << "  " << s.doc;
  return line.str();
}

}  // namespace

int listPasses(const std::vector<std::string>& pluginPaths) {
  PassRegistry registry = PassRegistry::withBuiltins();
  loadPlugins(pluginPaths, registry, {"--plugin", "", ""});
  for (const auto& name : registry.names()) {
    const PassType& type = *registry.find(name);
    std::cout << name << ": " << type.doc << "\n  params:\n";
    if (type.params.empty()) std::cout << "    (none)\n";
    for (const auto& p : type.params) {
      std::cout << "    " << std::left << std::setw(18) << p.name << std::setw(7)
                << paramTypeName(p.type) << " default " << std::setw(10) << p.defaultValue.dump();
      const std::string range = describeRange(p);
      if (!range.empty()) std::cout << " " << range;
      std::cout << "  " << p.doc << "\n";
    }
    const auto pass = type.create(checkParams(type.params, nlohmann::json::object(), {}));
    std::cout << "  slots:\n";
    for (const auto& s : pass->slots()) std::cout << "    " << slotLine(s) << "\n";
  }
  return 0;
}

void addLensOptions(CLI::App& cmd, LensOptions& options) {
  cmd.add_option("--graph", options.graphPath, "take the camera block of this graph file");
  cmd.add_option("--set", options.overrides, "camera.FIELD=VALUE")->take_all();
  cmd.add_option("--depth", options.depths,
                 "planar depths in metres to give the CoC of (negative in front of the focus)")
      ->take_all();
  cmd.add_option("--width", options.width, "image width in pixels")->capture_default_str();
  cmd.add_option("--height", options.height, "image height in pixels (default: the width)");
  cmd.add_option("--scene", options.scenePath,
                 "FILE.gltf|FILE.glb|builtin:NAME: the camera, focal length and focus a render of "
                 "it would use");
  cmd.add_option("--camera-index", options.cameraIndex, "which glTF camera to use");
}

int printLens(const LensOptions& options) {
  GraphFile file;
  file.path = "--set";
  if (!options.graphPath.empty()) {
    PassRegistry registry = PassRegistry::withBuiltins();
    file = loadGraphFile(options.graphPath, {}, registry);
  }
  for (const auto& o : options.overrides) {
    if (o.rfind("camera.", 0) != 0)
      throw InputError("--set " + o + ": lens takes camera.FIELD=VALUE only");
    applyOverride(file, o);
  }
  if (options.width < 1) throw InputError("--width must be at least 1");
  const int height = options.height ? options.height : options.width;
  if (height < 1) throw InputError("--height must be at least 1");
  // --scene, else the graph's own, else none: the lens alone.
  const std::string sceneSpec =
      options.scenePath.empty() ? file.scene.value_or("") : options.scenePath;
  const Scene scene = sceneSpec.empty() ? Scene{} : loadScene(sceneSpec, {options.cameraIndex});
  const Camera camera = resolveCamera(file.camera, scene, {options.width, height}, file.where());
  const Lens lens = Lens::of(camera, options.width);
  const LensSummary summary = summarizeLens(camera, {options.width, height});
  auto metres = [](double v) {
    return std::isinf(v) ? std::string("infinity") : formatNumber(v) + " m";
  };
  auto point = [](glm::dvec3 v) {
    return formatNumber(v.x) + ", " + formatNumber(v.y) + ", " + formatNumber(v.z);
  };
  if (!scene.name.empty())
    std::cout << "scene               " << scene.name
              << (scene.camera ? " (its camera " + std::to_string(options.cameraIndex) + ")"
                               : std::string(" (framed: it has no camera)"))
              << "\n"
              << "position            " << point(camera.position) << "\n"
              << "target              " << point(camera.target) << "\n";
  std::cout << std::setprecision(6) << "focal length        " << summary.focalLengthMm << " mm\n"
            << "f-number            " << summary.fNumber << "\n"
            << "aperture diameter   " << summary.apertureDiameterMm << " mm\n"
            << "sensor width        " << summary.sensorWidthMm << " mm (" << options.width
            << " px)\n"
            << "vertical fov        " << summary.verticalFovDeg << " deg (" << height << " px)\n"
            << "horizontal fov      " << summary.horizontalFovDeg << " deg\n"
            << "focus distance      " << metres(summary.focusDistanceM) << "\n"
            << "coc model           " << summary.cocModel << "\n"
            << "overscan            " << summary.overscanPx << " px each side\n";
  if (camera.cocModel == CocModel::Linear) {
    std::cout << "near blur full at   " << metres(summary.nearEndM) << " and nearer\n"
              << "near blur starts at " << metres(summary.nearStartM) << "\n"
              << "far blur starts at  " << metres(summary.farStartM) << "\n"
              << "far blur full at    " << metres(summary.farEndM) << " and farther\n"
              << "largest coc         " << summary.largestCocPx << " px ("
              << summary.largestCocPercent << " % of the width)\n";
  } else {
    std::cout << "hyperfocal distance " << metres(summary.hyperfocalM) << "\n"
              << "near limit          " << metres(summary.nearLimitM) << "\n"
              << "far limit           " << metres(summary.farLimitM) << "\n"
              << "coc at infinity     " << summary.cocAtInfinityPx << " px\n";
  }
  for (double z : options.depths)
    std::cout << "coc at " << metres(z) << "  " << lens.signedCocPixels(z) << " px\n";
  return 0;
}

}  // namespace dof
