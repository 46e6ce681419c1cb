#pragma once
// The viewer's key bindings in one table: what GLFW input and `--events` scripts dispatch
// through, and what --help and H print.
#include <optional>
#include <string>

namespace dof::viewer {

enum class Action {
  FocusAtCursor,
  FNumberDown,
  FNumberUp,
  FocalLengthDown,
  FocalLengthUp,
  CycleBlades,
  NextResource,
  PreviousResource,
  SavePng,
  ToggleHelp,
  Reset,
  ToggleShotPlaying,
  ShotFrameBack,
  ShotFrameForward,
  Quit,
};

// Printable controls come as characters (so they follow the keyboard layout), case-blind.
std::optional<Action> actionForCharacter(unsigned codepoint);
// Tab, shift+Tab, Escape, space and the left and right arrows come as keys: GLFW key codes
// and modifier bits.
std::optional<Action> actionForKey(int glfwKey, int glfwMods);
// A key as an --events script names it: one character ("]", "f") or Tab, shift+Tab, Escape,
// space, Left, Right.
std::optional<Action> actionForName(const std::string& name);

// Every control, mouse included, a line each: keys, then what they do, in columns padded
// with spaces, or split by `separator`.
std::string controlsHelp(const std::string& separator = "");

}  // namespace dof::viewer
