#pragma once
// `dofgraph view`: a graph file live in a GLFW window. It runs the graph only when something
// changed (camera, lens, files) or a progressive pass is still refining, follows edits to the
// graph, scene, plugin and shader files, and keeps the last good picture through a broken edit.
#include <stdexcept>
#include <string>

#include "graph/renderer.h"

namespace dof::viewer {

struct ViewOptions {
  RenderRequest request;
  int frames = 0;          // stop after this many frames; 0 runs until the window closes
  std::string screenshot;  // the window's pixels at the end, as a PNG
  std::string eventsPath;  // an input script (event_script.h)
  // While a drag is held, render at half size where a full-size run took longer than this;
  // negative: never.
  double previewMs = 150.0;
  bool verbose = false;
  // A shot file to play (docs/shots.md): its camera each frame, in real time; in a bounded or
  // scripted run (frames or eventsPath set) a shot frame a window frame, the same each run.
  std::string shotPath;
};

// No window could open: no display, or no OpenGL 4.5 core context on it.
struct NoDisplayError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Returns the exit code. Throws InputError for a bad option, graph or scene at the start.
int runViewer(ViewOptions options);

}  // namespace dof::viewer
