// Translucent surfaces (BLEND, KHR_materials_transmission): composited over what is behind in
// the pinhole render whatever order the file lists them in, left out of the depth a glass does
// not hide, and see-through in the linked lists: a blurred pane in front of the focus and a
// sharp one show what is behind them as the accumulation buffer does.
#include <gtest/gtest.h>

#include <cmath>

#include "image/metrics.h"
#include "pass_harness.h"
#include "render_helpers.h"
#include "scene/environment_light.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

Material blended(glm::vec3 color, float alpha) {
  Material m;
  m.baseColor = glm::vec4(color, alpha);
  m.alphaMode = AlphaMode::Blend;
  m.unlit = true;
  return m;
}

const float* centrePixel(const ImageF& image) {
  return image.at(image.width / 2, image.height / 2);
}

TEST(Transparency, BlendedQuadsCompositeFarToNearWhateverTheirOrderInTheFile) {
  // Unlit: red at alpha 0.5 at 1 m, listed first, green at alpha 0.5 at 2 m, over an opaque blue
  // backdrop at 3 m: 0.5 red + 0.25 green + 0.25 blue, exactly (over, far to near).
  Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -1.0f, glm::vec3(1, 0, 0)},
                           {{-0.6f, -0.6f}, {0.6f, 0.6f}, -2.0f, glm::vec3(0, 1, 0)},
                           {{-1.0f, -1.0f}, {1.0f, 1.0f}, -3.0f, glm::vec3(0, 0, 1)}});
  scene.materials[0] = blended({1, 0, 0}, 0.5f);
  scene.materials[1] = blended({0, 1, 0}, 0.5f);
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, scene);
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const ImageF color = forward.texture("color");
  const float* c = centrePixel(color);
  EXPECT_NEAR(c[0], 0.5f, 1e-3f);
  EXPECT_NEAR(c[1], 0.25f, 1e-3f);
  EXPECT_NEAR(c[2], 0.25f, 1e-3f);
}

TEST(Transparency, ATransmissivePaneLetsItsTintedShareThrough) {
  // Lit, white, rough, factor 1, no light and no sky: it sends nothing of its own and passes
  // base · (1 − s) of the unlit backdrop (0.2, 0.6, 1.0), s = 0.04·A + B at (n·v 1, roughness 1).
  Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -1.0f, glm::vec3(1)},
                           {{-1.0f, -1.0f}, {1.0f, 1.0f}, -3.0f, glm::vec3(0.2f, 0.6f, 1.0f)}});
  scene.materials[0] = Material{};
  scene.materials[0].baseColor = glm::vec4(1.0f, 0.5f, 1.0f, 1.0f);
  scene.materials[0].roughness = 1.0f;
  scene.materials[0].transmission = 1.0f;
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, scene,
                      Background{.ambient = 0.0f});
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const std::vector<glm::vec2> table = splitSumBrdfTable(32);
  const glm::vec2 ab = table[31 * 32 + 31];  // the texel nearest (1, 1)
  const float pass = 1.0f - (0.04f * ab.x + ab.y);
  const ImageF color = forward.texture("color");
  const float* c = centrePixel(color);
  EXPECT_NEAR(c[0], 0.2f * pass, 2e-3f);
  EXPECT_NEAR(c[1], 0.6f * 0.5f * pass, 2e-3f);
  EXPECT_NEAR(c[2], 1.0f * pass, 2e-3f);
}

TEST(Transparency, TheDepthIsOfWhatTheGlassDoesNotHide) {
  Scene scene = quadScene({{{-0.3f, -0.3f}, {0.3f, 0.3f}, -1.0f, glm::vec3(1)},
                           {{-1.0f, -1.0f}, {1.0f, 1.0f}, -3.0f, glm::vec3(1)}});
  scene.materials[0] = blended({1, 1, 1}, 0.9f);
  PassHarness depth("depth", nlohmann::json::object(), {32, 32}, scene);
  depth.camera() = originCamera(50, 2, 2);
  depth.run();
  const ImageF linearDepth = depth.texture("linear_depth");
  EXPECT_NEAR(centrePixel(linearDepth)[0], 3.0f, 1e-4f);
}

// builtin:glass at 192², f/1 (the graphs' own), against 256 lens samples.
ImageF glassRender(const std::string& graph, std::vector<std::string> overrides = {}) {
  if (graph == "accumulation.json") {
    overrides.push_back("accumulation.samples=256");
    overrides.push_back("accumulation.progress=false");
  }
  return renderOnce(graphRequest(graph, "builtin:glass", {192, 192}, overrides));
}

void expectPixelsAgree(const ImageF& a, const ImageF& reference,
                       const std::vector<glm::ivec2>& pixels, float tolerance,
                       const std::string& what) {
  for (const glm::ivec2 p : pixels)
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(a.at(p.x, p.y)[ch], reference.at(p.x, p.y)[ch], tolerance)
          << what << " at " << p.x << "," << p.y << " channel " << ch;
}

TEST(Transparency, ABlurredPaneInFrontOfTheFocusIsSeeThroughInTheLists) {
  // The blue pane at 0.5 m (CoC 16 px) over the left of the view: inside it, the wall and the
  // boxes show through its 0.6 of the light, blurred, as the accumulation buffer has them.
  const ImageF reference = glassRender("accumulation.json");
  const ImageF ppll = glassRender("ppll_dof.json");
  expectPixelsAgree(ppll, reference, {{40, 60}, {60, 130}, {30, 150}}, 0.04f, "front pane");
  // The pane tints what is behind it: over 40² blocks of the checker wall (3 × 3 cells), blue
  // minus red is −0.36 in the open and −0.01 under the pane.
  auto blueOverRed = [](const ImageF& image, int x0, int y0) {
    double sum = 0;
    for (int y = y0; y < y0 + 40; ++y)
      for (int x = x0; x < x0 + 40; ++x) sum += image.at(x, y)[2] - image.at(x, y)[0];
    return sum / 1600.0;
  };
  EXPECT_GT(blueOverRed(reference, 20, 40) - blueOverRed(reference, 110, 130), 0.25);
  EXPECT_NEAR(blueOverRed(ppll, 20, 40), blueOverRed(reference, 20, 40), 0.02);
}

TEST(Transparency, ASharpPaneShowsWhatIsBehindItBlurred) {
  // Focused on the amber pane at 2.2 m: it is sharp, the wall at 4 m behind it blurred.
  const std::vector<std::string> focus = {"camera.focus_distance_m=2.2"};
  const ImageF reference = glassRender("accumulation.json", focus);
  const ImageF ppll = glassRender("ppll_dof.json", focus);
  expectPixelsAgree(ppll, reference, {{150, 60}, {170, 90}, {130, 50}}, 0.04f, "rear pane");
  // Measured 39.69 dB (34.04 without the margin past the frame, where the blurred wall runs off).
  EXPECT_GT(compareImages(ppll, reference).psnr, 38.7);
  // Through it the checker shows (an opaque pane would be one flat amber): the green channel's
  // spread over a 40² block inside it, 0.27 in both.
  auto spread = [](const ImageF& image) {
    double sum = 0, squares = 0;
    for (int y = 45; y < 85; ++y)
      for (int x = 130; x < 170; ++x) {
        sum += image.at(x, y)[1];
        squares += double(image.at(x, y)[1]) * image.at(x, y)[1];
      }
    return std::sqrt(squares / 1600.0 - (sum / 1600.0) * (sum / 1600.0));
  };
  EXPECT_GT(spread(reference), 0.2);
  EXPECT_NEAR(spread(ppll), spread(reference), 0.02);
}

}  // namespace
}  // namespace dof::test
