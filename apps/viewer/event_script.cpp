#include "event_script.h"

#include <GLFW/glfw3.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "image/image_io.h"

namespace dof::viewer {
namespace {

class LineReader {
 public:
  LineReader(const std::string& line, const std::string& where) : in_(line), where_(where) {}

  std::string word(const char* what) {
    std::string w;
    if (!(in_ >> w)) throw InputError(where_ + ": expected " + what);
    return w;
  }
  double number(const char* what) {
    const std::string w = word(what);
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(w, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != w.size() || !std::isfinite(v))
      throw InputError(where_ + ": expected " + what + ", got '" + w + "'");
    return v;
  }
  glm::dvec2 point() { return {number("a pixel x"), number("a pixel y")}; }
  int button(bool dragging) {
    const std::string b = word("a mouse button");
    if (b == "left") return GLFW_MOUSE_BUTTON_LEFT;
    if (b == "middle") return GLFW_MOUSE_BUTTON_MIDDLE;
    if (b == "right" && !dragging) return GLFW_MOUSE_BUTTON_RIGHT;
    throw InputError(where_ + ": unknown mouse button '" + b + "' (left, middle" +
                     (dragging ? "" : ", right") + ")");
  }
  bool shiftFlag() {
    std::string w;
    if (!(in_ >> w)) return false;
    if (w != "shift") throw InputError(where_ + ": expected 'shift' or the end, got '" + w + "'");
    return true;
  }
  void end() {
    std::string extra;
    if (in_ >> extra) throw InputError(where_ + ": unexpected '" + extra + "'");
  }
  const std::string& where() const { return where_; }

 private:
  std::istringstream in_;
  std::string where_;
};

ScriptEvent parseLine(LineReader& r, const std::string& command) {
  using T = ScriptEvent::Type;
  ScriptEvent e;
  e.type = T::Wait;
  if (command == "wait") {
    const double n = r.number("a number of frames");
    if (n < 0 || n != std::floor(n) || n > 1e6)
      throw InputError(r.where() + ": wait takes a whole number of frames");
    e.frames = static_cast<int>(n);
  } else if (command == "move") {
    e.type = T::Move;
    e.from = r.point();
  } else if (command == "click") {
    e.type = T::Click;
    e.button = r.button(false);
    e.from = r.point();
    e.shift = r.shiftFlag();
  } else if (command == "drag") {
    e.type = T::Drag;
    e.button = r.button(true);
    e.from = r.point();
    e.to = r.point();
    e.shift = r.shiftFlag();
  } else if (command == "press" || command == "release") {
    e.type = command == "press" ? T::Press : T::Release;
    e.button = r.button(false);
    e.from = r.point();
    if (e.type == T::Press) e.shift = r.shiftFlag();
  } else if (command == "scroll") {
    e.type = T::Scroll;
    e.steps = r.number("wheel steps");
  } else if (command == "key") {
    e.type = T::Key;
    const std::string name = r.word("a key");
    const auto action = actionForName(name);
    if (!action) throw InputError(r.where() + ": no control is bound to key '" + name + "'");
    e.action = *action;
  } else if (command == "screenshot") {
    e.type = T::Screenshot;
    e.path = r.word("a .png path");
    if (!isPngPath(e.path)) throw InputError(r.where() + ": a screenshot is a .png, not " + e.path);
  } else if (command == "wait-file") {
    e.type = T::WaitFile;
    e.path = r.word("a path");
  } else if (command == "quit") {
    e.type = T::Quit;
  } else {
    throw InputError(r.where() + ": unknown event '" + command +
                     "' (wait, move, click, drag, press, release, scroll, key, screenshot, "
                     "wait-file, quit)");
  }
  r.end();
  return e;
}

}  // namespace

std::vector<ScriptEvent> parseEventScript(const std::string& text, const std::string& path) {
  std::vector<ScriptEvent> events;
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    LineReader reader(line, path + ":" + std::to_string(number));
    std::istringstream probe(line);
    std::string command;
    if (!(probe >> command)) continue;
    reader.word("an event");
    ScriptEvent e = parseLine(reader, command);
    e.line = number;
    events.push_back(std::move(e));
  }
  return events;
}

std::vector<ScriptEvent> readEventScript(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot read the events file");
  std::stringstream text;
  text << in.rdbuf();
  return parseEventScript(text.str(), path);
}

}  // namespace dof::viewer
