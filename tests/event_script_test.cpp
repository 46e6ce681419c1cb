// The viewer's --events scripts and key bindings: each line parses to its event, and each
// mistake is named by file and line.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include "base/error.h"
#include "input_error.h"
#include "viewer/event_script.h"

namespace dof::test {
namespace {

using viewer::Action;
using viewer::ScriptEvent;

std::string parseError(const std::string& text) {
  return inputErrorOf([&] { viewer::parseEventScript(text, "ev.txt"); });
}

TEST(EventScript, EveryEventParses) {
  const auto events = viewer::parseEventScript(R"(# a test
wait 3
move 10 20
click right 64 32   # focus there

drag left 1 2 30 40 shift
scroll -2.5
key ]
key shift+Tab
screenshot out/shot.png
wait-file flag
quit
press middle 5 6 shift
release middle 7 8
)",
                                               "ev.txt");
  ASSERT_EQ(events.size(), 12u);
  using T = ScriptEvent::Type;
  EXPECT_EQ(events[0].type, T::Wait);
  EXPECT_EQ(events[0].frames, 3);
  EXPECT_EQ(events[1].from, glm::dvec2(10, 20));
  EXPECT_EQ(events[2].type, T::Click);
  EXPECT_EQ(events[2].button, GLFW_MOUSE_BUTTON_RIGHT);
  EXPECT_EQ(events[2].line, 4);
  EXPECT_EQ(events[3].type, T::Drag);
  EXPECT_TRUE(events[3].shift);
  EXPECT_EQ(events[3].to, glm::dvec2(30, 40));
  EXPECT_EQ(events[4].steps, -2.5);
  EXPECT_EQ(events[5].action, Action::FNumberUp);
  EXPECT_EQ(events[6].action, Action::PreviousResource);
  EXPECT_EQ(events[7].path, "out/shot.png");
  EXPECT_EQ(events[8].type, T::WaitFile);
  EXPECT_EQ(events[9].type, T::Quit);
  EXPECT_EQ(events[10].type, T::Press);
  EXPECT_EQ(events[10].button, GLFW_MOUSE_BUTTON_MIDDLE);
  EXPECT_TRUE(events[10].shift);
  EXPECT_EQ(events[11].type, T::Release);
  EXPECT_EQ(events[11].from, glm::dvec2(7, 8));
}

TEST(EventScript, MistakesNameFileAndLine) {
  EXPECT_EQ(parseError("wait 1\njump 3"),
            "ev.txt:2: unknown event 'jump' (wait, move, click, drag, press, release, scroll, key, "
            "screenshot, wait-file, quit)");
  EXPECT_EQ(parseError("click left 10"), "ev.txt:1: expected a pixel y");
  EXPECT_EQ(parseError("click up 1 2"),
            "ev.txt:1: unknown mouse button 'up' (left, middle, right)");
  EXPECT_EQ(parseError("drag right 1 2 3 4"),
            "ev.txt:1: unknown mouse button 'right' (left, middle)");
  EXPECT_EQ(parseError("move 1 x"), "ev.txt:1: expected a pixel y, got 'x'");
  EXPECT_EQ(parseError("wait 1.5"), "ev.txt:1: wait takes a whole number of frames");
  EXPECT_EQ(parseError("key z"), "ev.txt:1: no control is bound to key 'z'");
  EXPECT_EQ(parseError("screenshot a.jpg"), "ev.txt:1: a screenshot is a .png, not a.jpg");
  EXPECT_EQ(parseError("quit now"), "ev.txt:1: unexpected 'now'");
  EXPECT_EQ(parseError("click left 1 2 ctrl"), "ev.txt:1: expected 'shift' or the end, got 'ctrl'");
  EXPECT_NE(parseError("wait nan"), "");
}

TEST(Controls, CharactersFollowTheLayoutKeysTheirCodes) {
  EXPECT_EQ(viewer::actionForCharacter('F'), Action::FocusAtCursor);
  EXPECT_EQ(viewer::actionForCharacter('f'), Action::FocusAtCursor);
  EXPECT_EQ(viewer::actionForCharacter('['), Action::FNumberDown);
  EXPECT_EQ(viewer::actionForCharacter('+'), Action::FocalLengthUp);
  EXPECT_EQ(viewer::actionForCharacter('_'), Action::FocalLengthDown);
  EXPECT_EQ(viewer::actionForCharacter('z'), std::nullopt);
  EXPECT_EQ(viewer::actionForCharacter(0x00e9), std::nullopt);
  EXPECT_EQ(viewer::actionForKey(GLFW_KEY_TAB, 0), Action::NextResource);
  EXPECT_EQ(viewer::actionForKey(GLFW_KEY_TAB, GLFW_MOD_SHIFT), Action::PreviousResource);
  EXPECT_EQ(viewer::actionForKey(GLFW_KEY_ESCAPE, 0), Action::Quit);
  EXPECT_EQ(viewer::actionForKey(GLFW_KEY_F, 0), std::nullopt);  // F comes as a character
}

TEST(Controls, HelpListsEveryControl) {
  const std::string help = viewer::controlsHelp();
  for (const char* key : {"left drag", "middle drag", "wheel", "right click, F", "[  ]",
                          "-  =", "B ", "Tab, shift+Tab", "P ", "H ", "R ", "Q, Escape"})
    EXPECT_NE(help.find(key), std::string::npos) << key;
  EXPECT_NE(viewer::controlsHelp("\t").find("wheel\tdolly"), std::string::npos);
}

}  // namespace
}  // namespace dof::test
