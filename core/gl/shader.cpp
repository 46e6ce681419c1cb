#include "gl/shader.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>
#include <sstream>

#include "base/error.h"
#include "base/text.h"

#ifndef DOFGRAPH_SHADER_DIR
#error "DOFGRAPH_SHADER_DIR must name the shaders directory"
#endif

namespace dof {

namespace fs = std::filesystem;

ShaderLibrary::ShaderLibrary(std::string directory) : directories_{std::move(directory)} {}

std::string ShaderLibrary::defaultDirectory() {
  const char* env = std::getenv("DOFGRAPH_SHADER_DIR");
  if (env && *env) return env;
  std::error_code ec;
  const fs::path installed =
      fs::read_symlink("/proc/self/exe", ec).parent_path() / "../share/dofgraph/shaders";
  if (!ec && fs::is_directory(installed, ec)) return fs::weakly_canonical(installed).string();
  return DOFGRAPH_SHADER_DIR;
}

void ShaderLibrary::addDirectory(const std::string& directory) {
  if (std::find(directories_.begin(), directories_.end(), directory) == directories_.end())
    directories_.push_back(directory);
}

// Messages name the host's shaders as shaders/..., a plugin's by their full path.
ShaderLibrary::Found ShaderLibrary::found(const std::string& path) const {
  const std::string host = directories_.front() + "/";
  return {path, path.rfind(host, 0) == 0 ? "shaders/" + path.substr(host.size()) : path};
}

ShaderLibrary::Found ShaderLibrary::find(const std::string& file) const {
  for (const auto& directory : directories_)
    if (fs::is_regular_file(directory + "/" + file)) return found(directory + "/" + file);
  return found(directories_.front() + "/" + file);  // not found: reading it says so
}

ShaderLibrary::Found ShaderLibrary::findInclude(const std::string& file,
                                                const std::string& includer) const {
  const std::string beside = (fs::path(includer).parent_path() / file).string();
  return fs::is_regular_file(beside) ? found(beside) : find(file);
}

void ShaderLibrary::expand(const Found& file, const std::string& defines, Source& out, int depth) {
  if (depth > 16) throw InputError(file.display + ": #include nests too deep");
  const std::string text = readTextFile(file.path);
  filesRead_.insert(file.path);
  const int index = static_cast<int>(out.fileOfIndex.size());
  out.fileOfIndex.push_back(file.display);
  static const std::regex include(R"(^\s*#include\s+"([^"]+)\"\s*$)");
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    std::smatch m;
    if (std::regex_match(line, m, include)) {
      expand(findInclude(m[1].str(), file.path), defines, out, depth + 1);
      out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(index) + "\n";
    } else {
      out.text += line + "\n";
      if (depth == 0 && line.rfind("#version", 0) == 0 && number == 1) {
        if (!defines.empty()) out.text += defines + "\n";
        out.text += "#line 2 0\n";
      }
    }
  }
}

ShaderLibrary::Source ShaderLibrary::load(const std::string& file, const std::string& defines) {
  Source source;
  expand(find(file), defines, source, 0);
  return source;
}

std::string ShaderLibrary::locate(const std::string& log, const Source& source) const {
  // Mesa writes "0:12(5): error: ...", NVIDIA "0(12) : error ...": source string, then line.
  static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
  std::istringstream lines(log);
  std::string line, out;
  while (std::getline(lines, line)) {
    std::smatch m;
    if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
      const size_t index = std::stoul(m[1].str());
      const std::string file =
          index < source.fileOfIndex.size() ? source.fileOfIndex[index] : "shader";
      out += file + ":" + m[2].str() + ": " + m[3].str() + "\n";
    } else if (!line.empty()) {
      out += line + "\n";
    }
  }
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

GLuint ShaderLibrary::program(const std::vector<std::string>& files, const std::string& defines) {
  const std::string key = join(files, "|") + "#" + defines;
  if (auto it = programs_.find(key); it != programs_.end()) return it->second.id();

  GlProgram program(glCreateProgram());
  std::vector<GLuint> shaders;
  for (const auto& file : files) {
    GLenum stage = 0;
    const auto ext = file.substr(file.find_last_of('.') + 1);
    if (ext == "vert") stage = GL_VERTEX_SHADER;
    if (ext == "frag") stage = GL_FRAGMENT_SHADER;
    if (ext == "comp") stage = GL_COMPUTE_SHADER;
    if (ext == "geom") stage = GL_GEOMETRY_SHADER;
    if (!stage) throw InputError("shaders/" + file + ": unknown shader stage '." + ext + "'");
    const Source source = load(file, defines);
    const GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
      GLint length = 0;
      glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
      std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
      glGetShaderInfoLog(shader, length, nullptr, log.data());
      glDeleteShader(shader);
      for (GLuint s : shaders) glDeleteShader(s);
      throw InputError("shader compile error:\n" + locate(log.c_str(), source));
    }
    glAttachShader(program.id(), shader);
    shaders.push_back(shader);
  }
  glLinkProgram(program.id());
  for (GLuint s : shaders) glDeleteShader(s);
  GLint linked = 0;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (!linked) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw InputError("shader link error (" + join(files, ", ") + "): " + log.c_str());
  }
  const GLuint id = program.id();
  programs_.emplace(key, std::move(program));
  return id;
}

}  // namespace dof
