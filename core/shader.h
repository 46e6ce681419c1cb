#pragma once
// GLSL programs from shaders/, one file a stage, shared code by #include "file.glsl".
// Compile errors name the file and line they occur in.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gl.h"

namespace dof {

class ShaderLibrary {
 public:
  explicit ShaderLibrary(std::string directory);
  // The directory of DOFGRAPH_SHADER_DIR, else the source tree's shaders/.
  static std::string defaultDirectory();

  // Links the stages named by file (forward.vert, forward.frag, ppll_sort.comp); the stage
  // comes from the extension. `defines` go after #version. Cached by files and defines.
  // Throws InputError naming the shader file and line on a compile or link error.
  GLuint program(const std::vector<std::string>& files, const std::string& defines = "");

  // Every file read so far, includes too (the viewer watches them).
  const std::set<std::string>& filesRead() const { return filesRead_; }
  const std::string& directory() const { return directory_; }

 private:
  struct Source {
    std::string text;
    std::vector<std::string> fileOfIndex;  // #line source-string number → file
  };
  Source load(const std::string& file, const std::string& defines);
  void expand(const std::string& file, const std::string& defines, Source& out, int depth);
  std::string locate(const std::string& log, const Source& source) const;

  std::string directory_;
  std::map<std::string, GlProgram> programs_;
  std::set<std::string> filesRead_;
};

}  // namespace dof
