// The shader search path: the host's shaders/ first, then a plugin's folder; includes beside
// the including file, then on the path; messages name the file where the error is.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gl/shader.h"
#include "gl_environment.h"
#include "input_error.h"
#include "test_paths.h"

namespace dof::test {
namespace {

namespace fs = std::filesystem;

TEST(ShaderLibrary, FindsPluginShadersAfterTheHostsAndIncludesBesideThem) {
  gl();
  const std::string plugin = scratchDir("shader-library-plugin");
  std::ofstream(plugin + "/tint.frag") << "#version 450 core\n"
                                          "#include \"tint_colour.glsl\"\n"
                                          "#include \"include/lens.glsl\"\n"
                                          "layout(location = 0) out vec4 o_color;\n"
                                          "void main() { o_color = vec4(kTint, 1.0); }\n";
  std::ofstream(plugin + "/tint_colour.glsl") << "const vec3 kTint = vec3(1.0, 0.5, 0.25);\n";
  ShaderLibrary shaders(ShaderLibrary::defaultDirectory());
  EXPECT_THROW(shaders.program({"include/fullscreen.vert", "tint.frag"}), InputError);
  shaders.addDirectory(plugin);
  EXPECT_NE(shaders.program({"include/fullscreen.vert", "tint.frag"}), 0u);
  const auto& read = shaders.filesRead();
  EXPECT_TRUE(read.count(plugin + "/tint_colour.glsl")) << "included beside tint.frag";
  EXPECT_TRUE(read.count(ShaderLibrary::defaultDirectory() + "/include/lens.glsl"));
}

TEST(ShaderLibrary, ErrorsNameTheHostsShadersRelativeAndAPluginsInFull) {
  gl();
  const std::string plugin = scratchDir("shader-library-errors");
  std::ofstream(plugin + "/broken.frag") << "#version 450 core\n"
                                            "layout(location = 0) out vec4 o_color;\n"
                                            "void main() { o_color = vec3(1.0); }\n";
  ShaderLibrary shaders(ShaderLibrary::defaultDirectory());
  shaders.addDirectory(plugin);
  const std::string broken = inputErrorOf([&] {
    shaders.program({"include/fullscreen.vert", "broken.frag"});
  });
  EXPECT_NE(broken.find(plugin + "/broken.frag:3:"), std::string::npos) << broken;
  const std::string missing = inputErrorOf([&] { shaders.program({"nowhere/none.frag"}); });
  EXPECT_NE(missing.find("nowhere/none.frag"), std::string::npos) << missing;
}

}  // namespace
}  // namespace dof::test
