// field_composite: each pixel's share of focus, far and near by its CoC, and the near field
// over the rest with its coverage, against the formula worked by hand.
#include <gtest/gtest.h>

#include "pass_harness.h"

namespace dof::test {
namespace {

ImageF row(std::initializer_list<glm::vec4> texels) {
  ImageF image{int(texels.size()), 1, {}};
  for (const glm::vec4& t : texels) image.rgba.insert(image.rgba.end(), {t.r, t.g, t.b, t.a});
  return image;
}

TEST(FieldCompositePass, SharesByCocAndTheNearFieldOverThem) {
  PassHarness pass("field_composite", nlohmann::json::object(), {5, 1});
  const glm::vec4 sharp(0.9f, 0.8f, 0.7f, 1.0f), far(0.1f, 0.2f, 0.3f, 1.0f);
  pass.setTexture("sharp", row({sharp, sharp, sharp, sharp, sharp}));
  // In focus, 1 px behind (half far: smoothstep(0.5, 1.5, 1)), far, near, near with nothing
  // found behind it.
  pass.setTexture("coc", Format::R32F,
                  row({glm::vec4(0), glm::vec4(1), glm::vec4(9), glm::vec4(-9), glm::vec4(-9)}));
  pass.setTexture("far", row({far, far, far, far, far}));
  const glm::vec4 near(0.25f, 0.0f, 0.0f, 0.5f);  // premultiplied red, half coverage
  pass.setTexture("near", row({glm::vec4(0), near, glm::vec4(0), near, near}));
  const glm::vec4 hidden(0.0f, 0.0f, 1.0f, 1.0f);
  pass.setTexture("hidden", row({hidden, hidden, hidden, hidden, glm::vec4(0)}));
  pass.run();
  const ImageF out = pass.texture("color");
  const glm::vec3 expected[5] = {
      glm::vec3(sharp),  // the sharp colour
      glm::vec3(0.25f, 0, 0) + 0.5f * (0.5f * glm::vec3(sharp) + 0.5f * glm::vec3(far)),
      glm::vec3(far),                                          // the blurred far
      glm::vec3(0.25f, 0, 0) + 0.5f * glm::vec3(hidden),       // near over the guess
      glm::vec3(0.25f, 0, 0) + 0.5f * glm::vec3(0.5f, 0, 0)};  // near's own colour
  for (int x = 0; x < 5; ++x)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at(x, 0)[c], expected[x][c], 1e-5) << x << c;
}

TEST(FieldCompositePass, HalfResolutionFieldsAreUpsampledBilinearly) {
  PassHarness pass("field_composite", nlohmann::json::object(), {4, 1});
  pass.setTexture("sharp", row({glm::vec4(0), glm::vec4(0), glm::vec4(0), glm::vec4(0)}));
  pass.setTexture("coc", Format::R32F,
                  row({glm::vec4(9), glm::vec4(9), glm::vec4(9), glm::vec4(9)}));
  // Two far texels for four pixels, 4 px wide texels: shares use a 2-px texel, 9 px is far.
  const ImageF far = row({glm::vec4(0, 0, 0, 1), glm::vec4(1, 1, 1, 1)});
  pass.setTexture("far", far);
  pass.setTexture("near", row({glm::vec4(0), glm::vec4(0)}));
  pass.setTexture("hidden", row({glm::vec4(0), glm::vec4(0)}));
  pass.run();
  const ImageF out = pass.texture("color");
  const float expected[4] = {0.0f, 0.25f, 0.75f, 1.0f};  // centres at ¼, ¾, 1¼, 1¾ texels
  for (int x = 0; x < 4; ++x) EXPECT_NEAR(out.at(x, 0)[0], expected[x], 1e-3) << x;
}

}  // namespace
}  // namespace dof::test
