#include "controls.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <cstring>
#include <sstream>

namespace dof::viewer {
namespace {

struct CharacterBinding {
  char character;
  Action action;
};

// '+' and '_' too: the shifted '=' and '-' on most layouts.
const CharacterBinding kCharacters[] = {
    {'f', Action::FocusAtCursor},   {'[', Action::FNumberDown},     {']', Action::FNumberUp},
    {'-', Action::FocalLengthDown}, {'_', Action::FocalLengthDown}, {'=', Action::FocalLengthUp},
    {'+', Action::FocalLengthUp},   {'b', Action::CycleBlades},     {'p', Action::SavePng},
    {'h', Action::ToggleHelp},      {'r', Action::Reset},           {'q', Action::Quit},
};

struct HelpLine {
  const char* keys;
  const char* what;
};

const HelpLine kHelp[] = {
    {"left drag", "orbit about the target"},
    {"middle drag", "pan (or shift + left drag)"},
    {"wheel", "dolly toward / away from the target"},
    {"right click, F", "focus at the depth under the cursor"},
    {"[  ]", "f-number down / up (a full stop)"},
    {"-  =", "focal length down / up"},
    {"B", "aperture blades: 0 (circle), 5, 6, 8"},
    {"Tab, shift+Tab", "next / previous resource of the graph"},
    {"P", "save what is shown as a PNG"},
    {"H", "this help, in the window"},
    {"R", "reset the camera to the graph file's"},
    {"space", "with --shot: pause / play"},
    {"left, right", "with --shot: a frame back / forward (paused)"},
    {"Q, Escape", "quit"},
};

}  // namespace

std::optional<Action> actionForCharacter(unsigned codepoint) {
  if (codepoint > 127) return std::nullopt;
  const char c = static_cast<char>(std::tolower(static_cast<int>(codepoint)));
  for (const auto& b : kCharacters)
    if (b.character == c) return b.action;
  return std::nullopt;
}

std::optional<Action> actionForKey(int glfwKey, int glfwMods) {
  if (glfwKey == GLFW_KEY_TAB)
    return (glfwMods & GLFW_MOD_SHIFT) ? Action::PreviousResource : Action::NextResource;
  if (glfwKey == GLFW_KEY_ESCAPE) return Action::Quit;
  if (glfwKey == GLFW_KEY_SPACE) return Action::ToggleShotPlaying;
  if (glfwKey == GLFW_KEY_LEFT) return Action::ShotFrameBack;
  if (glfwKey == GLFW_KEY_RIGHT) return Action::ShotFrameForward;
  return std::nullopt;
}

std::optional<Action> actionForName(const std::string& name) {
  if (name == "Tab") return actionForKey(GLFW_KEY_TAB, 0);
  if (name == "shift+Tab") return actionForKey(GLFW_KEY_TAB, GLFW_MOD_SHIFT);
  if (name == "Escape") return actionForKey(GLFW_KEY_ESCAPE, 0);
  if (name == "space") return actionForKey(GLFW_KEY_SPACE, 0);
  if (name == "Left") return actionForKey(GLFW_KEY_LEFT, 0);
  if (name == "Right") return actionForKey(GLFW_KEY_RIGHT, 0);
  if (name.size() == 1) return actionForCharacter(static_cast<unsigned char>(name[0]));
  return std::nullopt;
}

std::string controlsHelp(const std::string& separator) {
  std::ostringstream s;
  for (const auto& line : kHelp) {
    s << line.keys;
    if (separator.empty())
      s << std::string(20 - std::strlen(line.keys), ' ');
    else
      s << separator;
    s << line.what << "\n";
  }
  return s.str();
}

}  // namespace dof::viewer
