#pragma once
// `dofgraph view --events FILE`: input events replayed one line a frame, so every control can
// be driven by a test or a script.
//
//   # a comment               blank lines and comments are skipped
//   wait N                     N frames with no event
//   move X Y                   the cursor to window pixel (X, Y), x right, y down
//   click left|middle|right X Y [shift]
//   drag left|middle X0 Y0 X1 Y1 [shift]   press at the first point, release at the second
//   press left|middle|right X Y [shift]    a button down there (moves drag it while held)
//   release left|middle|right X Y
//   scroll STEPS               the wheel, positive toward the scene
//   key NAME                   one character (f ] - = b p h r q) or Tab, shift+Tab, Escape,
//                              space, Left, Right
//   screenshot FILE.png        the window's pixels once this frame is drawn
//   wait-file PATH             frames go by until PATH exists (at most 60 s)
//   quit
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "controls.h"

namespace dof::viewer {

struct ScriptEvent {
  enum class Type {
    Wait,
    Move,
    Click,
    Drag,
    Press,
    Release,
    Scroll,
    Key,
    Screenshot,
    WaitFile,
    Quit
  };
  Type type = Type::Wait;
  int line = 0;
  int frames = 0;  // Wait
  int button = 0;  // Click, Drag, Press, Release: GLFW_MOUSE_BUTTON_*
  bool shift = false;
  glm::dvec2 from{0.0};
  glm::dvec2 to{0.0};  // Drag's end
  double steps = 0.0;  // Scroll
  Action action{};     // Key
  std::string path;    // Screenshot, WaitFile
};

// Throws InputError naming the file and line of the first mistake.
std::vector<ScriptEvent> parseEventScript(const std::string& text, const std::string& path);
std::vector<ScriptEvent> readEventScript(const std::string& path);

}  // namespace dof::viewer
