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

// A shader as the list names it: under the host's shader folder relative to it, so a copy of
// the folder (DOFGRAPH_SHADER_DIR) finds the same references; a plugin's by its own path.
std::string listedName(const fs::path& file) {
  const fs::path host = fs::weakly_canonical(ShaderLibrary::defaultDirectory());
  const fs::path relative = fs::weakly_canonical(file).lexically_relative(host);
  return !relative.empty() && *relative.begin() != ".." ? relative.string() : file.string();
}

fs::path listedPath(const std::string& name) {
  const fs::path p(name);
  return p.is_absolute() ? p : fs::path(ShaderLibrary::defaultDirectory()) / p;
}

// One line a shader the render read: the hash of its text, then its name.
std::string shaderList(const std::set<std::string>& files) {
  std::string list;
  for (const auto& f : files) list += hashOf(readTextFile(f)) + " " + listedName(f) + "\n";
  return list;
}

// Whether every shader of the list is there and as it was.
bool shadersUnchanged(const std::string& listFile) {
  std::ifstream in(listFile);
  if (!in) return false;
  std::string line;
  int shaders = 0;
  while (std::getline(in, line)) {
    const size_t space = line.find(' ');
    if (space == std::string::npos) return false;
    const fs::path file = listedPath(line.substr(space + 1));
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

}  // namespace dof
