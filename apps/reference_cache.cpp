#include "reference_cache.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>
#include <string>

#include "base/text.h"
#include "gl/shader.h"

namespace dof {
namespace {
namespace fs = std::filesystem;

// Raised when the C++ renders a reference differently (2: textures looked up at each jittered
// sample's own footprint; 3: glTF PBR lights and translucent surfaces sorted object by object),
// so cached references from before are not used.
constexpr int kReferenceRevision = 3;

std::string hashOf(const std::string& text) {
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

std::string referenceKey(const RenderRequest& r) {
  std::string key = readTextFile(r.graphPath) + "\n" + r.scene.value_or("") + "\n" +
                    std::to_string(r.size.x) + "x" + std::to_string(r.size.y) + "\n" +
                    std::to_string(kReferenceRevision);
  for (const auto& o : r.overrides) key += "\n" + o;
  if (r.scene && fs::is_regular_file(*r.scene))
    key += "\n" + std::to_string(fs::last_write_time(*r.scene).time_since_epoch().count());
  return hashOf(key);
}

// The host's shader folder, which the list names its shaders relative to, so that a copy of the
// folder (DOFGRAPH_SHADER_DIR) finds the same references; a plugin's shaders go by their own
// path.
fs::path hostShaders() {
  return fs::weakly_canonical(ShaderLibrary::defaultDirectory());
}

// One line a shader the render read: the hash of its text, then its name.
std::string shaderList(const std::set<std::string>& files) {
  const fs::path host = hostShaders();
  std::string list;
  for (const auto& f : files) {
    const fs::path relative = fs::weakly_canonical(f).lexically_relative(host);
    const bool under = !relative.empty() && *relative.begin() != "..";
    list += hashOf(readTextFile(f)) + " " + (under ? relative.string() : f) + "\n";
  }
  return list;
}

// Whether every shader of the list is there and as it was.
bool shadersUnchanged(const std::string& listFile) {
  std::ifstream in(listFile);
  if (!in) return false;
  const fs::path host = hostShaders();
  std::string line;
  int shaders = 0;
  while (std::getline(in, line)) {
    const size_t space = line.find(' ');
    if (space == std::string::npos) return false;
    const fs::path name(line.substr(space + 1));
    const fs::path file = name.is_absolute() ? name : host / name;
    if (!fs::is_regular_file(file) || hashOf(readTextFile(file.string())) != line.substr(0, space))
      return false;
    ++shaders;
  }
  return shaders > 0;
}

}  // namespace

ImageF cachedRender(const RenderRequest& request, const std::string& cacheDir,
                    const GlContext& gl) {
  const std::string key = cacheDir + "/" + referenceKey(request);
  if (fs::is_regular_file(key + ".exr") && shadersUnchanged(key + ".shaders"))
    return readImage(key + ".exr");
  Renderer renderer(request, gl);
  renderer.render(false);
  ImageF image = renderer.output();
  writeImage(key + ".exr", image);
  std::ofstream(key + ".shaders") << shaderList(renderer.shaders().filesRead());
  return image;
}

std::vector<ImageF> cachedShotRender(const RenderRequest& request, const Shot& shot,
                                     const std::string& cacheDir, const GlContext& gl) {
  const std::string key =
      cacheDir + "/" + hashOf(referenceKey(request) + "\n" + readTextFile(shot.path));
  auto frameFile = [&](int frame) { return key + "-" + std::to_string(frame) + ".exr"; };
  std::vector<ImageF> frames;
  if (shadersUnchanged(key + ".shaders")) {
    for (int f = 0; f < shot.frames && fs::is_regular_file(frameFile(f)); ++f)
      frames.push_back(readImage(frameFile(f)));
    if (int(frames.size()) == shot.frames) return frames;
  }
  frames.clear();
  Renderer renderer(request, gl);
  const std::vector<Camera> cameras = renderer.shotCameras(shot, shot.frames - 1);
  for (int f = 0; f < shot.frames; ++f) {
    renderer.setCamera(cameras[size_t(f)]);
    renderer.render(false);
    frames.push_back(renderer.output());
    writeImage(frameFile(f), frames.back());
  }
  std::ofstream(key + ".shaders") << shaderList(renderer.shaders().filesRead());
  return frames;
}

}  // namespace dof
