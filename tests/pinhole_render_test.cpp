// graphs/pinhole.json on builtin:cubes: cubes where they project, background elsewhere.
#include <gtest/gtest.h>

#include <stb/stb_image_write.h>
#include <algorithm>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_environment.h"
#include "graph/renderer.h"
#include "render_helpers.h"
#include "test_paths.h"

namespace dof::test {
namespace {

RenderRequest pinhole(glm::ivec2 size, std::vector<std::string> overrides = {}) {
  return graphRequest("pinhole.json", "builtin:cubes", size, std::move(overrides));
}

// The pixel a world point projects to, rows top-down as ImageF stores them.
glm::ivec2 project(const Camera& camera, glm::ivec2 size, glm::dvec3 p) {
  const glm::dvec4 clip =
      projectionMatrix(camera, double(size.x) / size.y) * viewMatrix(camera) * glm::dvec4(p, 1.0);
  const glm::dvec2 ndc = glm::dvec2(clip) / clip.w;
  return {int((ndc.x * 0.5 + 0.5) * size.x), int((0.5 - ndc.y * 0.5) * size.y)};
}

TEST(PinholeRender, CubesWhereTheyProjectBackgroundElsewhere) {
  const glm::ivec2 size(128, 128);
  Renderer renderer(pinhole(size), gl());
  renderer.render();
  const ImageF image = renderer.output();
  ASSERT_EQ(image.width, 128);

  // The nearest cube whose centre lands well inside the frame.
  const Scene& scene = renderer.scene();
  const Camera& cam = renderer.camera();
  double best = 1e9;
  glm::ivec2 pixel(-1);
  glm::vec3 color(0.0f);
  for (const DrawRange& d : scene.draws) {
    glm::dvec3 c(0.0);
    for (uint32_t i = 0; i < d.indexCount; ++i)
      c += glm::dvec3(scene.vertices[scene.indices[d.firstIndex + i]].position);
    c /= d.indexCount;
    const glm::ivec2 px = project(cam, size, c);
    const double distance = glm::length(c - cam.position);
    if (px.x > 8 && px.y > 8 && px.x < size.x - 8 && px.y < size.y - 8 && distance < best) {
      best = distance;
      pixel = px;
      color = glm::vec3(scene.materials[d.material].baseColor);
    }
  }
  ASSERT_GE(pixel.x, 0);
  const float* p = image.at(pixel.x, pixel.y);
  // White light on the base colour: the pixel is the base colour scaled, channel ratios kept
  // (a little specular aside).
  const float scale = (p[0] + p[1] + p[2]) / (color.r + color.g + color.b);
  EXPECT_GT(scale, 0.1f);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], color[c] * scale, 0.05f) << "channel " << c;

  // The top rows see only the black background.
  for (int x = 0; x < size.x; ++x)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(image.at(x, 0)[c], 0.0f) << "x " << x;
}

TEST(PinholeRender, BackgroundColorAndEnvironment) {
  const glm::ivec2 size(64, 64);
  Renderer colored(pinhole(size, {"background.color=[0.25,0.5,1]"}), gl());
  colored.render();
  const ImageF coloredImage = colored.output();
  const float* sky = coloredImage.at(32, 0);
  EXPECT_FLOAT_EQ(sky[0], 0.25f);
  EXPECT_FLOAT_EQ(sky[1], 0.5f);
  EXPECT_FLOAT_EQ(sky[2], 1.0f);

  // A uniform environment at infinity shows its radiance wherever no geometry is.
  const std::string hdr = scratchDir("environment") + "/uniform.hdr";
  std::vector<float> env(16 * 8 * 3);
  for (size_t i = 0; i < env.size(); i += 3) {
    env[i] = 2.0f;
    env[i + 1] = 0.5f;
    env[i + 2] = 0.125f;
  }
  ASSERT_TRUE(stbi_write_hdr(hdr.c_str(), 16, 8, 3, env.data()));
  Renderer withEnv(pinhole(size, {"background.environment=" + hdr}), gl());
  withEnv.render();
  const ImageF envImage = withEnv.output();
  const float* e = envImage.at(32, 0);
  EXPECT_NEAR(e[0], 2.0f, 0.02f);
  EXPECT_NEAR(e[1], 0.5f, 0.01f);
  EXPECT_NEAR(e[2], 0.125f, 0.005f);
}

TEST(PinholeRender, ExposureScalesRadiance) {
  Renderer base(pinhole({32, 32}, {"background.color=[0.1,0.1,0.1]"}), gl());
  Renderer brighter(pinhole({32, 32}, {"background.color=[0.1,0.1,0.1]", "camera.exposure_ev=2"}),
                    gl());
  base.render();
  brighter.render();
  // Two stops: every pixel four times as bright, the background's 0.1 and the scene's alike.
  const ImageF a = base.output(), b = brighter.output();
  EXPECT_NEAR(a.at(0, 0)[0], 0.1f, 1e-3f);
  EXPECT_NEAR(b.at(0, 0)[0], 0.4f, 4e-3f);
  double sum = 0;
  for (size_t i = 0; i < a.rgba.size(); i += 4)
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(b.rgba[i + c], 4.0f * a.rgba[i + c], 4e-3f * std::max(1.0f, a.rgba[i + c]));
      sum += a.rgba[i + c];
    }
  EXPECT_GT(sum / (0.75 * double(a.rgba.size())), 0.1);  // the scene lit over the background
}

}  // namespace
}  // namespace dof::test
