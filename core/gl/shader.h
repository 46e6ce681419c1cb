#pragma once
// GLSL programs, one file a stage, found on a search path: the host's shaders/ first, then the
// folder each plugin names. A program names its files relative to a search folder
// ("splat/sprite.vert", "include/fullscreen.vert"); an #include "file.glsl" is looked up beside
// the including file, then on the search path ("include/lens.glsl"). Compile errors name the
// file and line they occur in.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace dof {

class ShaderLibrary {
 public:
  explicit ShaderLibrary(std::string directory);
  // DOFGRAPH_SHADER_DIR, else an installed dofgraph's share/dofgraph/shaders beside its
  // program, else the source tree's shaders/.
  static std::string defaultDirectory();
  // Searched after the folders already there (a plugin's shaders).
  void addDirectory(const std::string& directory);

  // Links the stages named by file (forward/shade.frag, ppll_sort/sort_lists.comp); the stage
  // comes from the extension. `defines` go after #version. Cached by files and defines.
  // Throws InputError naming the shader file and line on a compile or link error.
  GLuint program(const std::vector<std::string>& files, const std::string& defines = "");

  // Every file read so far, includes too (the viewer watches them).
  const std::set<std::string>& filesRead() const { return filesRead_; }

 private:
  struct Source {
    std::string text;
    std::vector<std::string> fileOfIndex;  // #line source-string number → file
  };
  struct Found {
    std::string path;     // to read
    std::string display;  // in messages: shaders/... for the host's, the full path for others
  };
  Found found(const std::string& path) const;
  Found find(const std::string& file) const;
  Found findInclude(const std::string& file, const std::string& includer) const;
  Source load(const std::string& file, const std::string& defines);
  void expand(const Found& file, const std::string& defines, Source& out, int depth);
  std::string locate(const std::string& log, const Source& source) const;

  std::vector<std::string> directories_;
  std::map<std::string, GlProgram> programs_;
  std::set<std::string> filesRead_;
};

}  // namespace dof
