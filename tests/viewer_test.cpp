// `dofgraph view` in a real X server (ctest starts Xvfb): its pixels match `dofgraph render`,
// a right click focuses, Tab shows the graph's textures, the accumulation graph refines, and
// edits to the graph and shader files re-render while a broken edit keeps the last picture.
#include <gtest/gtest.h>
#include <stb/stb_image.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "base/text.h"
#include "gl_environment.h"
#include "graph/executor.h"
#include "graph/renderer.h"
#include "render_helpers.h"
#include "run_command.h"
#include "scratch_test.h"
#include "test_paths.h"
#include "viewer/resource_view.h"

namespace dof::test {
namespace {
namespace fs = std::filesystem;

struct Png {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;
  const uint8_t* at(int x, int y) const { return &rgba[(size_t(y) * width + x) * 4]; }
};

Png readPng(const std::string& path) {
  Png png;
  int channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &png.width, &png.height, &channels, 4);
  if (!data) throw std::runtime_error(path + ": cannot read the PNG");
  png.rgba.assign(data, data + size_t(png.width) * png.height * 4);
  stbi_image_free(data);
  return png;
}

// The largest difference of an RGB channel, in 8-bit steps, over rows [top, bottom).
int largestStep(const Png& a, const Png& b, int top = 0, int bottom = -1) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  if (bottom < 0) bottom = a.height;
  int worst = 0;
  for (int y = top; y < bottom; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
  return worst;
}

Png fromImage(const ImageF& image) {
  return {image.width, image.height, encodeSrgb8(image)};
}

class Viewer : public ScratchTest {
 protected:
  // `dofgraph view ARGS` run from the scratch directory.
  CommandResult view(const std::string& args, const std::string& env = "") {
    return runCommand("cd " + dir_ + " && " + env + " " + dofgraphExe() + " view " + args);
  }
};

TEST_F(Viewer, ShowsWhatRenderWrites) {
  for (const std::string g : {"pinhole.json", "ppll_dof.json"}) {
    const CommandResult v =
        view(graphFile(g) + " --size 96x80 --frames 2 --screenshot " + path("view.png"));
    ASSERT_EQ(v.code, 0) << v.output;
    const CommandResult r =
        dofgraph("render " + graphFile(g) + " --size 96x80 --out " + path("render.png"));
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_LE(largestStep(readPng(path("view.png")), readPng(path("render.png"))), 1) << g;
    EXPECT_NE(v.output.find("2 frames, 1 graph runs"), std::string::npos) << v.output;
  }
}

TEST_F(Viewer, PlaysAShotPausesAndStepsItsFrames) {
  // Three frames dollying in: paused on the first, two steps on, each frame shown as render
  // --shot writes it; the title's time and frame printed as it steps.
  const std::string shot = write("dolly.json", R"({"fps": 10, "frames": 3, "keys": [
      {"t": 0, "position": [0, 1, 9], "target": [0, 0, 0]}, {"t": 0.2, "position": [0, 1, 6]}]})");
  const std::string events =
      write("steps.txt", "key space\nwait 1\nscreenshot " + path("first.png") +
                             "\nkey Right\nkey Right\nwait 1\nscreenshot " + path("third.png") +
                             "\nquit\n");
  const CommandResult v =
      view(graphFile("pinhole.json") + " --size 80x64 --shot " + shot + " --events " + events);
  ASSERT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("paused at 0.00 s, frame 1/3, paused"), std::string::npos) << v.output;
  EXPECT_NE(v.output.find("0.20 s, frame 3/3, paused"), std::string::npos) << v.output;
  const CommandResult r = dofgraph("render " + graphFile("pinhole.json") + " --size 80x64 --shot " +
                                   shot + " --out " + path("f_%d.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LE(largestStep(readPng(path("first.png")), readPng(path("f_0.png"))), 1);
  EXPECT_LE(largestStep(readPng(path("third.png")), readPng(path("f_2.png"))), 1);
  EXPECT_GT(largestStep(readPng(path("first.png")), readPng(path("third.png"))), 16);
}

TEST_F(Viewer, ABadGraphAtTheStartFailsAsRenderDoes) {
  const std::string bad = write("bad.json", R"({"passes": [{"name": "f", "type": "forwrd"}],
                                               "outputs": ["f.color"]})");
  const CommandResult v = view(bad + " --frames 1 --screenshot " + path("never.png"));
  EXPECT_EQ(v.code, 2);
  EXPECT_NE(v.output.find("dofgraph: " + bad +
                          ": pass 'f': field 'type': unknown pass type 'forwrd' (did you mean "
                          "'forward'?)"),
            std::string::npos)
      << v.output;
  EXPECT_FALSE(fs::exists(path("never.png")));
}

TEST_F(Viewer, RightClickFocusesOnTheNearestObject) {
  // The nearest surface away from the border, from the graph's own depth rendered headless.
  const RenderRequest request = inspectableRequest("ppll_dof.json", "builtin:cubes", {128, 128});
  Renderer headless(request, gl());
  headless.render();
  const CompiledGraph& g = headless.graph();
  const Resource& depthTexture =
      headless.executor().resource(g.resourceOf({"depth", "linear_depth"}));
  const ImageF depth = headless.cropped(readTexture(depthTexture));
  glm::ivec2 nearest{0};
  float z = 1e30f;
  for (int y = 24; y < 104; ++y)
    for (int x = 24; x < 104; ++x)
      if (depth.at(x, y)[0] < z) {
        z = depth.at(x, y)[0];
        nearest = {x, y};
      }
  ASSERT_LT(z, headless.camera().focusDistanceM * 0.7) << "no near object to focus on";

  const std::string events =
      write("focus.txt", "wait 1\nscreenshot " + path("before.png") + "\nclick right " +
                             std::to_string(nearest.x) + " " + std::to_string(nearest.y) +
                             "\nwait 2\nscreenshot " + path("after.png") + "\nquit\n");
  const CommandResult v = view(graphFile("ppll_dof.json") + " --size 128x128 --events " + events);
  ASSERT_EQ(v.code, 0) << v.output;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      v.output, m, std::regex(R"(focus ([0-9.e+-]+) m \(depth\.linear_depth at (\d+),(\d+)\))")))
      << v.output;
  EXPECT_NEAR(std::stod(m[1]), z, 1e-4 * z);
  EXPECT_EQ(std::stoi(m[2]), nearest.x);
  EXPECT_EQ(std::stoi(m[3]), nearest.y);

  // Sharp now: the picture is the graph's at that focus distance, rendered headless, and far
  // from the one before the click.
  RenderRequest refocused = inspectableRequest("ppll_dof.json", "builtin:cubes", {128, 128},
                                               {"camera.focus_distance_m=" + std::string(m[1])});
  refocused.scene = std::nullopt;  // the graph's own scene, as the viewer has it
  Renderer atFocus(refocused, gl());
  atFocus.render();
  const Png expectedAfter = fromImage(atFocus.output());
  EXPECT_LE(largestStep(readPng(path("after.png")), expectedAfter), 1);
  EXPECT_GT(largestStep(readPng(path("before.png")), expectedAfter), 32);
}

TEST_F(Viewer, TabShowsTheDepthAndTheOcclusionMap) {
  const std::string events = write(
      "tab.txt", "key Tab\nwait 1\nscreenshot " + path("depth.png") +
                     "\nkey Tab\nkey Tab\nkey Tab\nwait 1\nscreenshot " + path("occlusion.png") +
                     "\nkey shift+Tab\nkey shift+Tab\nkey shift+Tab\nkey shift+Tab\nwait "
                     "1\nscreenshot " +
                     path("output.png") + "\nquit\n");
  const CommandResult v = view(graphFile("ppll_dof.json") + " --size 96x96 --events " + events);
  ASSERT_EQ(v.code, 0) << v.output;
  EXPECT_NE(v.output.find("showing depth.linear_depth: r32f, false colour "), std::string::npos)
      << v.output;
  EXPECT_NE(v.output.find("showing occlusion.occlusion: r32f, false colour "), std::string::npos);
  EXPECT_NE(v.output.find("showing normalize.color: rgba16f"), std::string::npos);

  RenderRequest request = inspectableRequest("ppll_dof.json", "builtin:cubes", {96, 96});
  request.scene = std::nullopt;  // the graph's own scene
  Renderer headless(request, gl());
  headless.render();
  const CompiledGraph& g = headless.graph();
  auto expected = [&](const char* pass, const char* slot) {
    const Resource& r = headless.executor().resource(g.resourceOf({pass, slot}));
    return fromImage(
        viewer::displayTexture(headless.cropped(readTexture(r)), r.format, false).image);
  };
  const Png depth = readPng(path("depth.png"));
  EXPECT_LE(largestStep(depth, expected("depth", "linear_depth")), 1);
  EXPECT_LE(largestStep(readPng(path("occlusion.png")), expected("occlusion", "occlusion")), 1);
  EXPECT_LE(largestStep(readPng(path("output.png")), fromImage(headless.output())), 1);
  // False colour, not the picture: the near floor and the far cubes differ in hue.
  EXPECT_GT(largestStep(depth, readPng(path("output.png"))), 64);
}

TEST_F(Viewer, OrbitChangesTheViewAndResetReturnsToTheFile) {
  const std::string events =
      write("orbit.txt", "wait 1\nscreenshot " + path("start.png") +
                             "\ndrag left 20 40 60 40\nwait 1\nscreenshot " + path("orbited.png") +
                             "\nscroll 2\ndrag middle 30 30 40 50\nkey ]\nkey =\nkey b\nkey r\n"
                             "wait 1\nscreenshot " +
                             path("reset.png") + "\nkey p\nquit\n");
  const CommandResult v = view(graphFile("pinhole.json") + " --size 80x80 --events " + events);
  ASSERT_EQ(v.code, 0) << v.output;
  const Png start = readPng(path("start.png"));
  EXPECT_GT(largestStep(start, readPng(path("orbited.png"))), 32);
  EXPECT_EQ(largestStep(start, readPng(path("reset.png"))), 0);
  for (const char* said : {"f/4", "focal length 70 mm", "aperture blades 5",
                           "camera reset to the graph file's", "saved pinhole-forward_color-1.png"})
    EXPECT_NE(v.output.find(said), std::string::npos) << said << "\n" << v.output;
  EXPECT_EQ(largestStep(start, readPng(path("pinhole-forward_color-1.png"))), 0);
}

TEST_F(Viewer, AHeldDragRendersAtHalfSizeAndTheReleaseAtFullSize) {
  // --preview-ms 0: every drag previews. The preview is the half-size render, each of its
  // pixels 2x2 in the window; the release renders the full size, as a drag without preview.
  const std::string events =
      write("held.txt", "screenshot " + path("start.png") +
                            "\npress left 20 40\nmove 60 40\nscreenshot " + path("held.png") +
                            "\nrelease left 60 40\nwait 1\nscreenshot " + path("released.png") +
                            "\nquit\n");
  const CommandResult held =
      view(graphFile("ppll_dof.json") + " --size 96x96 --preview-ms 0 --events " + events);
  ASSERT_EQ(held.code, 0) << held.output;
  EXPECT_NE(held.output.find("graph runs (1 at preview size)"), std::string::npos) << held.output;
  const std::string plain = write(
      "plain.txt", "drag left 20 40 60 40\nwait 1\nscreenshot " + path("plain.png") + "\nquit\n");
  const CommandResult direct = view(graphFile("ppll_dof.json") + " --size 96x96 --events " + plain);
  ASSERT_EQ(direct.code, 0) << direct.output;
  EXPECT_EQ(direct.output.find("preview size"), std::string::npos) << direct.output;

  const Png h = readPng(path("held.png")), released = readPng(path("released.png"));
  EXPECT_EQ(largestStep(released, readPng(path("plain.png"))), 0);
  auto blocky = [](const Png& png) {
    for (int y = 0; y < png.height; y += 2)
      for (int x = 0; x < png.width; x += 2)
        for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(0, 1), glm::ivec2(1, 1)})
          for (int c = 0; c < 3; ++c)
            if (png.at(x, y)[c] != png.at(x + d.x, y + d.y)[c]) return false;
    return true;
  };
  EXPECT_TRUE(blocky(h));
  EXPECT_FALSE(blocky(released));
  // The preview shows the dragged view: averaged 2x2, the full picture of it is nearer the
  // preview than the picture before the drag is.
  auto distance = [&](const Png& full) {
    double sum = 0;
    for (int y = 0; y < h.height; y += 2)
      for (int x = 0; x < h.width; x += 2) {
        double mean = 0;
        for (int k = 0; k < 4; ++k) mean += full.at(x + k % 2, y + k / 2)[1] / 4.0;
        sum += std::abs(mean - h.at(x, y)[1]);
      }
    return sum;
  };
  EXPECT_LT(distance(released), 0.6 * distance(readPng(path("start.png"))));
}

TEST_F(Viewer, AccumulationRefinesAFewSamplesAFrame) {
  // 24 samples, 4 a run: the run at start and the first frame's hold 8, and after five
  // frames all 24 are in, as render makes them.
  const std::string set = " --set accumulation.samples=24 --set accumulation.progress=false";
  const CommandResult early = view(graphFile("accumulation.json") + " --size 64x64 --frames 1" +
                                   set + " --screenshot " + path("early.png"));
  ASSERT_EQ(early.code, 0) << early.output;
  const CommandResult done = view(graphFile("accumulation.json") + " --size 64x64 --frames 8" +
                                  set + " --screenshot " + path("done.png"));
  ASSERT_EQ(done.code, 0) << done.output;
  // 6 runs for all 24 samples: the frames after them cost nothing.
  EXPECT_NE(early.output.find("1 frames, 2 graph runs"), std::string::npos) << early.output;
  EXPECT_NE(done.output.find("8 frames, 6 graph runs"), std::string::npos) << done.output;
  const CommandResult r = dofgraph("render " + graphFile("accumulation.json") + " --size 64x64" +
                                   set + " --out " + path("render.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LE(largestStep(readPng(path("done.png")), readPng(path("render.png"))), 1);
  EXPECT_GT(largestStep(readPng(path("early.png")), readPng(path("render.png"))), 4);
}

// Waits for the viewer (in another thread) to write `file`.
bool appears(const std::string& file) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(file)) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

// Whole files, written aside and renamed over: the viewer watches them while the test edits,
// and must never catch one half-written (a reload of half a file is an error it would show).
void writeWhole(const std::string& file, const std::string& text) {
  std::ofstream(file + ".part") << text;
  fs::rename(file + ".part", file);
}

void replaceIn(const std::string& file, const std::string& from, const std::string& to) {
  std::string text = readTextFile(file);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from << " in " << file;
  text.replace(at, from.size(), to);
  writeWhole(file, text);
}

TEST_F(Viewer, FollowsEditsAndKeepsTheLastGoodPictureThroughBrokenOnes) {
  const std::string shaders = path("shaders");
  fs::copy(sourceDir() + "/shaders", shaders, fs::copy_options::recursive);
  fs::copy(graphFile("ppll_dof.json"), path("g.json"));
  std::string script;
  for (int step = 1; step <= 5; ++step) {
    if (step > 1) script += "wait-file " + path("edit" + std::to_string(step)) + "\nwait 3\n";
    script += "screenshot " + path("s" + std::to_string(step) + ".png") + "\n";
  }
  write("edits.txt", script + "quit\n");

  CommandResult result;
  std::thread viewer([&] {
    result = view("g.json --size 192x192 --events edits.txt", "DOFGRAPH_SHADER_DIR=" + shaders);
  });
  auto edit = [&](int step, const std::function<void()>& change) {
    if (!appears(path("s" + std::to_string(step - 1) + ".png"))) return;
    change();
    std::ofstream(path("edit" + std::to_string(step))) << "go";
  };
  const std::string normalize = shaders + "/normalize/normalize.frag";
  const std::string goodShader = readTextFile(normalize);
  edit(2, [&] { replaceIn(path("g.json"), "\"f_number\": 1.0", "\"f_number\": 16.0"); });
  edit(3, [&] { replaceIn(path("g.json"), "\"type\": \"occlusion\"", "\"type\": \"occlusoin\""); });
  edit(4, [&] {
    replaceIn(path("g.json"), "\"type\": \"occlusoin\"", "\"type\": \"occlusion\"");
    replaceIn(normalize, "void main() {", "void main() {\n  float broken = vec3(1.0);");
  });
  edit(5, [&] { writeWhole(normalize, goodShader); });
  viewer.join();
  ASSERT_EQ(result.code, 0) << result.output;

  const Png s1 = readPng(path("s1.png")), s2 = readPng(path("s2.png"));
  const CommandResult r =
      dofgraph("render " + path("g.json") + " --size 192x192 --out " + path("render.png"));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_LE(largestStep(s2, readPng(path("render.png"))), 1) << "the edit re-rendered";
  EXPECT_GT(largestStep(s1, s2), 16) << "f/16 is sharper than f/1";
  EXPECT_NE(result.output.find("reloaded g.json"), std::string::npos) << result.output;

  // Broken: the same message render gives, over the bottom of the last good picture.
  EXPECT_NE(result.output.find("dofgraph: g.json: pass 'occlusion': field 'type': unknown pass "
                               "type 'occlusoin' (did you mean 'occlusion'?)"),
            std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("shaders/normalize/normalize.frag:"), std::string::npos)
      << result.output;
  for (const char* broken : {"s3.png", "s4.png"}) {
    const Png b = readPng(path(broken));
    EXPECT_EQ(largestStep(s2, b, 0, 96), 0) << broken << ": the picture stays";
    EXPECT_GT(largestStep(s2, b, 150, 192), 64) << broken << ": the message shows";
  }
  // Fixed: the picture again, the message gone.
  EXPECT_LE(largestStep(s2, readPng(path("s5.png"))), 1);
}

}  // namespace
}  // namespace dof::test
