// The scene's shading (shaders/include/scene.glsl) a feature at a time, each against what the
// glTF specification's appendix and the split-sum environment light give by hand: a white
// dielectric under a uniform sky returns the sky (the white furnace), a smooth metal reflects it
// at its F0, the metallic-roughness texture's blue channel makes a surface metal, occlusion
// darkens only the sky's light, KHR_texture_transform moves the lookup, a mirror reflects the
// environment file's sky, and the environment's irradiance and BRDF table have their known
// values.
#include <gtest/gtest.h>

#include <cmath>

#include "pass_harness.h"
#include "scene/environment_light.h"
#include "test_paths.h"
#include "test_scenes.h"

namespace dof::test {
namespace {

// A lit (not unlit) quad 2 m in front of the camera, turned by `yawRad` about the vertical.
Scene litQuad(const Material& material, float yawRad = 0.0f) {
  Scene s = quadScene({{{-0.4f, -0.4f}, {0.4f, 0.4f}, -2.0f, glm::vec3(1.0f)}});
  s.materials[0] = material;
  const float c = std::cos(yawRad), si = std::sin(yawRad);
  for (Vertex& v : s.vertices) {
    const glm::vec3 p = v.position - glm::vec3(0, 0, -2);
    v.position = glm::vec3(c * p.x + si * p.z, p.y, -si * p.x + c * p.z) + glm::vec3(0, 0, -2);
    v.normal = glm::vec3(si, 0.0f, c);
    v.tangent = glm::vec4(c, 0.0f, -si, 1.0f);
  }
  s.computeBounds();
  return s;
}

// The centre pixel of a 32² forward render under a uniform sky of radiance `sky`.
glm::vec3 centre(const Scene& scene, double sky, Background background = {}) {
  background.ambient = static_cast<float>(sky);
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, scene, background);
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const ImageF color = forward.texture("color");
  const float* c = color.at(16, 16);
  return {c[0], c[1], c[2]};
}

// The BRDF table bilinearly, as the GPU reads it (texel centres at (i + 0.5) / size, clamped).
glm::vec2 tableAt(float nv, float roughness) {
  constexpr int kSize = 32;
  static const std::vector<glm::vec2> table = splitSumBrdfTable(kSize);
  auto axis = [](float t, int& i0, float& w) {
    const float x = std::clamp(t * kSize - 0.5f, 0.0f, float(kSize - 1));
    i0 = std::min(int(x), kSize - 2);
    w = x - float(i0);
  };
  int i, j;
  float wi, wj;
  axis(nv, i, wi);
  axis(roughness, j, wj);
  auto at = [&](int x, int y) { return table[size_t(y) * kSize + x]; };
  return glm::mix(glm::mix(at(i, j), at(i + 1, j), wi),
                  glm::mix(at(i, j + 1), at(i + 1, j + 1), wi), wj);
}

Material surface(glm::vec3 base, float metallic, float roughness) {
  Material m;
  m.baseColor = glm::vec4(base, 1.0f);
  m.metallic = metallic;
  m.roughness = roughness;
  return m;
}

TEST(PbrShading, AWhiteDielectricUnderAUniformSkyReturnsTheSky) {
  for (float roughness : {0.1f, 0.5f, 1.0f}) {
    const glm::vec3 c = centre(litQuad(surface(glm::vec3(1.0f), 0.0f, roughness)), 0.7);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c[ch], 0.7f, 1e-3f) << "roughness " << roughness;
  }
}

TEST(PbrShading, ASmoothMetalReflectsAUniformSkyAtItsF0) {
  const glm::vec3 f0(1.0f, 0.5f, 0.25f);
  const glm::vec2 ab = tableAt(1.0f, 0.03f);  // roughness 0 is drawn as 0.03
  EXPECT_GT(ab.x + ab.y, 0.98f);
  const glm::vec3 c = centre(litQuad(surface(f0, 1.0f, 0.0f)), 2.0);
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_NEAR(c[ch], 2.0f * (f0[ch] * ab.x + ab.y), 2e-3f) << ch;
    EXPECT_NEAR(c[ch], 2.0f * f0[ch], 0.04f) << ch;
  }
}

TEST(PbrShading, ARoughDielectricsAlbedoUnderAUniformSky) {
  // base·(1 − s) + s with s = 0.04·A + B: the diffuse share and the specular one.
  const glm::vec3 base(0.6f, 0.4f, 0.2f);
  const glm::vec2 ab = tableAt(1.0f, 1.0f);
  const float s = 0.04f * ab.x + ab.y;
  const glm::vec3 c = centre(litQuad(surface(base, 0.0f, 1.0f)), 1.0);
  for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(c[ch], base[ch] * (1.0f - s) + s, 2e-3f) << ch;
}

// A one-texel image of these bytes, linear (metallic-roughness and occlusion are not sRGB).
int addTexel(Scene& scene, uint8_t r, uint8_t g, uint8_t b) {
  scene.images.push_back(ImageRGBA8{1, 1, {r, g, b, 255}});
  return int(scene.images.size()) - 1;
}

TEST(PbrShading, TheMetallicRoughnessTexturesBlueMakesMetalAndGreenRoughness) {
  const glm::vec3 base(0.2f);
  // Factors 1 and 1; the texture's green 0 (smooth) and blue 255 (metal), then blue 0.
  const glm::vec2 ab = tableAt(1.0f, 0.03f);
  for (const uint8_t blue : {uint8_t(255), uint8_t(0)}) {
    Scene scene = litQuad(surface(base, 1.0f, 1.0f));
    scene.materials[0].metallicRoughnessTexture.image = addTexel(scene, 0, 0, blue);
    const glm::vec3 c = centre(scene, 1.0);
    const float f0 = blue ? base.r : 0.04f, diffuse = blue ? 0.0f : base.r;
    const float s = f0 * ab.x + ab.y;
    EXPECT_NEAR(c.r, diffuse * (1.0f - s) + s, 2e-3f) << "blue " << int(blue);
  }
}

TEST(PbrShading, OcclusionDarkensOnlyTheSkysLight) {
  Scene scene = litQuad(surface(glm::vec3(1.0f), 0.0f, 0.5f));
  scene.materials[0].occlusionTexture.image = addTexel(scene, 128, 0, 0);
  scene.materials[0].occlusionStrength = 0.5f;
  // 1 + 0.5·(128/255 − 1): the white furnace's sky scaled by 0.75098.
  EXPECT_NEAR(centre(scene, 1.0).g, 1.0f + 0.5f * (128.0f / 255.0f - 1.0f), 2e-3f);
  // A light is not occluded: with the sky at 0 the occlusion texture changes nothing.
  scene.lights = {Light{.type = Light::Type::Directional,
                        .color = glm::vec3(3.0f),
                        .direction = glm::vec3(0, 0, -1)}};
  Scene open = scene;
  open.materials[0].occlusionTexture = {};
  EXPECT_NEAR(centre(scene, 0.0).g, centre(open, 0.0).g, 1e-4f);
  EXPECT_GT(centre(open, 0.0).g, 0.5f);
}

TEST(PbrShading, TheTextureTransformMovesTheLookup) {
  // A 2×1 base colour texture, red then green; the quad's UVs are all (0, 0). Offset 0.25 puts
  // the lookup on the red texel's centre, 0.75 on the green's. Unlit: the texture itself.
  for (const float offset : {0.25f, 0.75f}) {
    Scene scene = litQuad(surface(glm::vec3(1.0f), 0.0f, 0.5f));
    scene.materials[0].unlit = true;
    scene.images.push_back(ImageRGBA8{2, 1, {255, 0, 0, 255, 0, 255, 0, 255}});
    scene.materials[0].baseColorTexture.image = 0;
    scene.materials[0].baseColorTexture.uvTransform = glm::mat3(1, 0, 0, 0, 1, 0, offset, 0, 1);
    const glm::vec3 c = centre(scene, 0.0);
    EXPECT_NEAR(c.r, offset < 0.5f ? 1.0f : 0.0f, 2e-3f) << offset;
    EXPECT_NEAR(c.g, offset < 0.5f ? 0.0f : 1.0f, 2e-3f) << offset;
  }
}

TEST(PbrShading, AMirrorReflectsTheEnvironmentsSky) {
  // An environment red (2, 0, 0) where u > 0.5 (x > 0) and blue (0, 0, 1) elsewhere. A mirror
  // quad turned 30° toward +x reflects the view ray (0, 0, −1) to (sin 60°, 0, cos 60°): red,
  // 60° from either border.
  ImageF sky{64, 32, std::vector<float>(64 * 32 * 4)};
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      float* p = sky.at(x, y);
      p[0] = x >= 32 ? 2.0f : 0.0f;
      p[2] = x >= 32 ? 0.0f : 1.0f;
      p[3] = 1.0f;
    }
  const std::string path = scratchDir("pbr-mirror") + "/halves.pfm";
  writeImage(path, sky);
  const glm::vec3 c = centre(litQuad(surface(glm::vec3(1.0f), 1.0f, 0.0f), float(M_PI / 6)), 0.0,
                             Background{.environmentPath = path});
  const glm::vec2 ab = tableAt(std::cos(float(M_PI / 6)), 0.03f);
  EXPECT_NEAR(c.r, 2.0f * (ab.x + ab.y), 0.02f);
  EXPECT_LT(c.b, 0.02f);
}

TEST(PbrShading, TheEnvironmentsIrradianceHasTheHemispheresValues) {
  // Radiance 1 above the horizon, 0 below: a white surface facing up reflects 1, facing down 0,
  // facing sideways 0.5 (nine harmonics hold these exactly), and a uniform sky of 3 gives 3.
  ImageF upper{128, 64, std::vector<float>(128 * 64 * 4, 0.0f)};
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 128; ++x) upper.at(x, y)[0] = 1.0f;  // rows top-down: the upper half
  const IrradianceSh sh = irradianceSh(upper);
  auto at = [&](glm::vec3 n) {
    const auto basis = shBasis(n);
    float e = 0.0f;
    for (int i = 0; i < 9; ++i) e += sh[i].r * basis[i];
    return e;
  };
  EXPECT_NEAR(at({0, 1, 0}), 1.0f, 0.01f);
  EXPECT_NEAR(at({0, -1, 0}), 0.0f, 0.01f);
  EXPECT_NEAR(at({1, 0, 0}), 0.5f, 0.01f);
  EXPECT_NEAR(at({0, 0, 1}), 0.5f, 0.01f);
  ImageF uniform{64, 32, std::vector<float>(64 * 32 * 4, 3.0f)};
  const IrradianceSh flat = irradianceSh(uniform);
  EXPECT_NEAR(flat[0].g * shBasis({0, 1, 0})[0], 3.0f, 0.01f);
  for (int i = 1; i < 9; ++i) EXPECT_NEAR(flat[i].g, 0.0f, 0.01f) << i;
}

TEST(PbrShading, TheBrdfTableConservesEnergyAndLosesItWithRoughness) {
  const std::vector<glm::vec2> table = splitSumBrdfTable(16);
  for (const glm::vec2& ab : table) {
    EXPECT_GE(ab.x, 0.0f);
    EXPECT_GE(ab.y, 0.0f);
    EXPECT_LE(ab.x + ab.y, 1.0f + 1e-4f);
  }
  const glm::vec2 smoothHeadOn = table[15], roughHeadOn = table[15 * 16 + 15];
  EXPECT_NEAR(smoothHeadOn.x + smoothHeadOn.y, 1.0f, 0.01f);
  EXPECT_LT(roughHeadOn.x + roughHeadOn.y, smoothHeadOn.x + smoothHeadOn.y - 0.05f);
  EXPECT_LT(smoothHeadOn.y, 0.01f);       // head on, Fresnel adds nothing to F0
  EXPECT_GT(table[0].y, smoothHeadOn.y);  // at grazing angles it does
}

}  // namespace
}  // namespace dof::test

namespace dof::test {
namespace {

TEST(PbrShading, ASpotLightsConeAndRangeFalloff) {
  // A spot at the camera pointing down −z, intensity 4 W/sr, cone 5° to 10°, range 2.5 m, onto a
  // rough white-ish dielectric 2 m away, head on (l = v = n): n·h = v·h = 1, F = 0.04, D = 1/π,
  // V = 1/4; E = 4/2² · (1 − (2/2.5)⁴) = 0.5904; radiance ((1 − F)·base/π + F·D·V)·E. Outside
  // the cone (the image's edge is 19° off the axis): nothing.
  const float base = 0.8f;
  Scene scene = litQuad(surface(glm::vec3(base), 0.0f, 1.0f));
  for (Vertex& v : scene.vertices) v.position *= glm::vec3(4.0f, 4.0f, 1.0f);
  scene.lights = {Light{.type = Light::Type::Spot,
                        .color = glm::vec3(4.0f),
                        .position = glm::vec3(0.0f),
                        .direction = glm::vec3(0, 0, -1),
                        .range = 2.5f,
                        .innerConeRad = float(5.0 * M_PI / 180.0),
                        .outerConeRad = float(10.0 * M_PI / 180.0)}};
  PassHarness forward("forward", nlohmann::json::object(), {32, 32}, scene,
                      Background{.ambient = 0.0f});
  forward.camera() = originCamera(50, 2, 2);
  forward.run();
  const ImageF color = forward.texture("color");
  const double e = 1.0 * (1.0 - std::pow(2.0 / 2.5, 4.0));
  const double expected = ((1.0 - 0.04) * base / M_PI + 0.04 / M_PI * 0.25) * e;
  EXPECT_NEAR(color.at(16, 16)[0], expected, 2e-3);
  EXPECT_NEAR(color.at(1, 16)[0], 0.0f, 1e-6f);
}

}  // namespace
}  // namespace dof::test
