// Procedural scenes that need no file: the thesis' cubes, partial-occlusion tests (a plant, a
// fence), bokeh points, lights behind a portrait, rows of small cubes across the focus, a
// foreground wholly in front of the focus and glass on both sides of it, each with its own
// camera.
#include <cmath>
#include <functional>
#include <map>

#include "base/error.h"
#include "base/text.h"
#include "scene/scene.h"

namespace dof {
namespace {

class SceneBuilder {
 public:
  explicit SceneBuilder(Scene& scene) : scene_(scene) {}

  int material(glm::vec3 color, int texture = -1) {
    Material m;
    m.baseColor = glm::vec4(color, 1.0f);
    m.baseColorTexture.image = texture;
    scene_.materials.push_back(m);
    return static_cast<int>(scene_.materials.size()) - 1;
  }

  // A black surface that emits `radiance`: a light.
  int emitter(glm::vec3 radiance) {
    Material m;
    m.baseColor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.emissive = radiance;
    scene_.materials.push_back(m);
    return static_cast<int>(scene_.materials.size()) - 1;
  }

  // An axis-aligned box, turned by `yawRad` about its vertical axis.
  void box(glm::vec3 center, glm::vec3 size, int mat, float yawRad = 0.0f) {
    const glm::vec3 h = size * 0.5f;
    const float c = std::cos(yawRad), s = std::sin(yawRad);
    auto turn = [&](glm::vec3 v) { return glm::vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); };
    static const glm::vec3 normals[6] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
    for (const glm::vec3& n : normals) {
      const glm::vec3 u = std::abs(n.y) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
      const glm::vec3 v = glm::cross(n, u);
      quad(center + turn(n * h), turn(u * h), turn(v * h), turn(n), mat);
    }
  }

  // A rectangle centred at `c` spanning ±a and ±b, facing `n` (wound counter-clockwise).
  void quad(glm::vec3 c, glm::vec3 a, glm::vec3 b, glm::vec3 n, int mat) {
    if (glm::dot(glm::cross(a, b), n) < 0.0f) std::swap(a, b);
    const uint32_t base = static_cast<uint32_t>(scene_.vertices.size());
    const glm::vec3 corners[4] = {c - a - b, c + a - b, c + a + b, c - a + b};
    const glm::vec2 uvs[4] = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    for (int i = 0; i < 4; ++i) scene_.vertices.push_back({corners[i], n, uvs[i], glm::vec4(0.0f)});
    const uint32_t first = static_cast<uint32_t>(scene_.indices.size());
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) scene_.indices.push_back(base + i);
    generateTangents(scene_.vertices, {scene_.indices.begin() + first, scene_.indices.end()}, base);
    if (!scene_.draws.empty() && scene_.draws.back().material == mat &&
        scene_.draws.back().firstIndex + scene_.draws.back().indexCount == first) {
      scene_.draws.back().indexCount += 6;
    } else {
      scene_.draws.push_back({first, 6, mat});
    }
  }

  // `color`: the radiance a white Lambertian surface facing the light reflects (its irradiance
  // over π).
  void directionalLight(glm::vec3 direction, glm::vec3 color) {
    Light l;
    l.type = Light::Type::Directional;
    l.direction = glm::normalize(direction);
    l.color = color * 3.14159265f;
    scene_.lights.push_back(l);
  }

 private:
  Scene& scene_;
};

// A fixed linear congruential sequence in [0, 1): the same scene every run.
class FixedRandom {
 public:
  explicit FixedRandom(uint32_t seed) : state_(seed) {}
  float operator()() {
    state_ = state_ * 1664525u + 1013904223u;
    return static_cast<float>(state_ >> 8) / static_cast<float>(1u << 24);
  }

 private:
  uint32_t state_;
};

glm::vec3 hueToRgb(float h) {
  const glm::vec3 k =
      glm::abs(glm::fract(glm::vec3(h) + glm::vec3(0.0f, 2.0f / 3, 1.0f / 3)) * 6.0f - 3.0f);
  return glm::clamp(k - 1.0f, 0.0f, 1.0f);
}

// 196 coloured cubes in 14 rows receding from 2 m to 15 m, each row wider so every cube
// stays in view, against a black background (thesis, ch. 4).
Scene cubes() {
  Scene scene;
  scene.name = "builtin:cubes";
  SceneBuilder b(scene);
  for (int row = 0; row < 14; ++row)
    for (int col = 0; col < 14; ++col) {
      const int i = row * 14 + col;
      const glm::vec3 color =
          0.15f + 0.85f * hueToRgb(static_cast<float>(col) / 14.0f + 0.03f * row);
      const float z = 4.0f - 1.0f * row;
      const float spacing = 0.28f + 0.058f * row;
      const glm::vec3 center((col - 6.5f) * spacing,
                             -1.0f + 0.16f * row + 0.4f * std::sin(0.9f * col + 1.7f * row), z);
      b.box(center, glm::vec3(0.25f), b.material(color), 0.35f * static_cast<float>(i));
    }
  b.directionalLight({-0.4f, -0.6f, -1.0f}, glm::vec3(1.6f));
  // Focused on the far rows, so the near ones blur (the thesis' Figure 4.1).
  scene.camera = SceneCamera{.position = {0.0, 0.3, 6.0},
                             .target = {0.0, -0.45, -4.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 9.0};
  scene.computeBounds();
  return scene;
}

ImageRGBA8 checkerImage(int size, int cells) {
  ImageRGBA8 img;
  img.width = img.height = size;
  img.pixels.resize(static_cast<size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool odd = ((x * cells / size) + (y * cells / size)) % 2;
      const float fine = 0.5f + 0.5f * std::sin(static_cast<float>(x + 2 * y) * 0.9f);
      const uint8_t v = static_cast<uint8_t>(odd ? 200 + 40 * fine : 40 + 30 * fine);
      uint8_t* p = &img.pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = v;
      p[1] = static_cast<uint8_t>(odd ? v : v / 2);
      p[2] = static_cast<uint8_t>(odd ? v / 2 : v);
      p[3] = 255;
    }
  return img;
}

// Thin stems and leaves 1.5 m from the camera in front of a detailed checker wall 10 m away:
// the blurred foreground must turn see-through and show the wall behind it.
Scene plant() {
  Scene scene;
  scene.name = "builtin:plant";
  scene.images.push_back(checkerImage(512, 32));
  SceneBuilder b(scene);
  const int wall = b.material(glm::vec3(1.0f), 0);
  const int green = b.material({0.15f, 0.6f, 0.12f});
  const int stem = b.material({0.35f, 0.45f, 0.1f});
  const int pot = b.material({0.7f, 0.3f, 0.15f});
  b.quad({0.0f, 1.0f, -6.0f}, {6.0f, 0.0f, 0.0f}, {0.0f, 4.5f, 0.0f}, {0, 0, 1}, wall);
  b.box({0.0f, -1.2f, -2.0f}, {12.0f, 0.2f, 8.0f}, b.material({0.5f, 0.5f, 0.45f}));
  b.box({1.6f, -0.4f, -3.5f}, {1.0f, 1.4f, 1.0f}, pot, 0.4f);
  // Stems rising diagonally close to the camera, with leaves along them.
  for (int s = 0; s < 5; ++s) {
    const float x = -0.4f + 0.2f * s;
    const float lean = 0.1f * (s - 2);
    for (int k = 0; k < 8; ++k) {
      const float t = static_cast<float>(k) / 7.0f;
      const glm::vec3 p(x + lean * t, -0.5f + 1.9f * t, 2.4f + 0.1f * (s % 3));
      b.box(p, {0.025f, 0.29f, 0.025f}, stem, 0.0f);
      if (k % 2 == 1) {
        const float side = (k + s) % 4 == 1 ? 1.0f : -1.0f;
        b.quad(p + glm::vec3(0.07f * side, 0.0f, 0.0f), {0.065f, 0.0f, 0.0f}, {0.0f, 0.03f, 0.01f},
               {0, 0, 1}, green);
      }
    }
  }
  b.directionalLight({-0.3f, -0.8f, -0.6f}, glm::vec3(1.4f));
  scene.camera = SceneCamera{.position = {0.0, 0.4, 4.0},
                             .target = {0.0, 0.4, -6.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 10.0};
  scene.computeBounds();
  return scene;
}

// Tiles 10 cm wide between grout lines one texel wide (5.6 mm: about a pixel at 512² from 4 m):
// the fine in-focus detail an aliased render shows first.
ImageRGBA8 tileImage(int size, int period) {
  ImageRGBA8 img;
  img.width = img.height = size;
  img.pixels.resize(static_cast<size_t>(size) * size * 4);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const bool grout = x % period == 0 || y % period == 0;
      const int tile = (x / period) * 7 + (y / period) * 3;
      uint8_t* p = &img.pixels[(static_cast<size_t>(y) * size + x) * 4];
      p[0] = grout ? 30 : static_cast<uint8_t>(170 + 12 * (tile % 5));
      p[1] = grout ? 30 : static_cast<uint8_t>(150 + 10 * (tile % 4));
      p[2] = grout ? 35 : static_cast<uint8_t>(120 + 15 * (tile % 3));
      p[3] = 255;
    }
  return img;
}

// A fence of 1 cm bars 0.6 m from the camera before a tiled wall in focus at 4 m: the bars blur
// (a CoC of 28 px at f/1.8, 512²) and must turn see-through over the sharp tiles.
Scene fence() {
  Scene scene;
  scene.name = "builtin:fence";
  scene.images.push_back(tileImage(512, 18));
  SceneBuilder b(scene);
  const int wall = b.material(glm::vec3(1.0f), 0);
  const int bar = b.material({0.09f, 0.1f, 0.08f});
  b.quad({0.0f, 0.0f, -4.0f}, {1.44f, 0.0f, 0.0f}, {0.0f, 1.44f, 0.0f}, {0, 0, 1}, wall);
  for (int i = -4; i <= 4; ++i)  // vertical bars 6 cm apart, across the whole view at 0.6 m
    b.box({0.06f * i + 0.013f, 0.0f, -0.6f}, {0.01f, 0.5f, 0.01f}, bar);
  b.box({0.0f, -0.08f, -0.61f}, {0.6f, 0.01f, 0.01f}, bar);  // one rail across them
  b.directionalLight({-0.2f, -0.3f, -1.0f}, glm::vec3(1.5f));
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 4.0};
  scene.computeBounds();
  return scene;
}

// Coloured boxes 1 to 3 m away before a checker backdrop at 28 m, focused at 30 m: everything
// lies in front of the focus plane, so every silhouette must spread over what is behind it.
Scene foreground() {
  Scene scene;
  scene.name = "builtin:foreground";
  scene.images.push_back(checkerImage(512, 16));
  SceneBuilder b(scene);
  b.quad({0.0f, 0.0f, -28.0f}, {14.0f, 0.0f, 0.0f}, {0.0f, 14.0f, 0.0f}, {0, 0, 1},
         b.material(glm::vec3(1.0f), 0));
  for (int i = 0; i < 7; ++i) {
    const float z = -1.0f - 0.33f * i;
    const float x = (i % 2 ? 0.35f : -0.3f) * (0.5f - z * 0.25f) + 0.05f * (i - 3);
    const float y = 0.18f * (i % 3 - 1) * -z;
    b.box({x, y, z}, glm::vec3(0.12f + 0.03f * i), b.material(hueToRgb(i / 7.0f)), 0.5f * i);
  }
  b.directionalLight({-0.4f, -0.6f, -1.0f}, glm::vec3(1.6f));
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 30.0};
  scene.computeBounds();
  return scene;
}

// Glass on both sides of the focus: three boxes in focus at 1.2 m before a checker wall at 4 m,
// a pale blue alpha-blended pane (alpha 0.4) at 0.5 m over the left of the view, blurred and
// see-through, and an amber transmissive pane (KHR_materials_transmission 0.85) at 2.2 m behind
// the boxes on the right, blurred with the wall it shows (CoCs of 15, 5 and 7 px at f/1.4, 256²).
Scene glass() {
  Scene scene;
  scene.name = "builtin:glass";
  scene.images.push_back(checkerImage(512, 20));
  SceneBuilder b(scene);
  b.quad({0.0f, 0.0f, -4.0f}, {1.8f, 0.0f, 0.0f}, {0.0f, 1.8f, 0.0f}, {0, 0, 1},
         b.material(glm::vec3(1.0f), 0));
  for (int i = 0; i < 3; ++i)
    b.box({-0.2f + 0.2f * i, -0.08f + 0.07f * i, -1.2f}, glm::vec3(0.1f),
          b.material(hueToRgb(0.1f + 0.3f * i)), 0.6f * i);
  const int front = b.material({0.6f, 0.8f, 1.0f});
  scene.materials[front].baseColor.a = 0.4f;
  scene.materials[front].alphaMode = AlphaMode::Blend;
  scene.materials[front].doubleSided = true;
  b.quad({-0.09f, 0.0f, -0.5f}, {0.1f, 0.0f, 0.0f}, {0.0f, 0.15f, 0.0f}, {0, 0, 1}, front);
  const int rear = b.material({1.0f, 0.7f, 0.3f});
  scene.materials[rear].transmission = 0.85f;
  scene.materials[rear].roughness = 0.1f;
  scene.materials[rear].doubleSided = true;
  b.quad({0.4f, 0.15f, -2.2f}, {0.35f, 0.0f, 0.0f}, {0.0f, 0.35f, 0.0f}, {0, 0, 1}, rear);
  b.directionalLight({-0.3f, -0.5f, -1.0f}, glm::vec3(1.5f));
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 1.2};
  scene.computeBounds();
  return scene;
}

// Small bright emissive cubes scattered from 3 to 12 m on black: isolated points whose
// bokeh shows the aperture's shape (the thesis' Fig. 4.2, cubes shrunk and spread out).
Scene bokeh() {
  Scene scene;
  scene.name = "builtin:bokeh";
  SceneBuilder b(scene);
  FixedRandom random(12345u);
  for (int i = 0; i < 60; ++i) {
    const float z = -3.0f - 9.0f * random();
    const float spread = 0.36f * -z;  // stay inside the 50 mm field of view
    const glm::vec3 center((random() * 2.0f - 1.0f) * spread, (random() * 2.0f - 1.0f) * spread, z);
    b.box(center, glm::vec3(0.03f * (0.6f - 0.1f * z)),
          b.emitter(4.0f * (0.25f + 0.75f * hueToRgb(random()))));
  }
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 1.0};
  scene.computeBounds();
  return scene;
}

// Night lights behind a portrait: small bright emitters 6 to 10 m away, before a dim lit wall
// at 12 m and behind a grey block in focus at 1.5 m, seen through an 85 mm lens. Each light is
// a few pixels among dim ones, so its bokeh shows whether a splat keeps a highlight's own disc
// where its neighbours are merged (the wall's), and a bladed aperture's shape on each.
Scene lights() {
  Scene scene;
  scene.name = "builtin:lights";
  scene.images.push_back(checkerImage(256, 24));
  SceneBuilder b(scene);
  b.quad({0.0f, 0.0f, -12.0f}, {3.0f, 0.0f, 0.0f}, {0.0f, 3.0f, 0.0f}, {0, 0, 1},
         b.material(glm::vec3(0.06f), 0));
  b.box({-0.08f, -0.05f, -1.5f}, {0.07f, 0.16f, 0.07f}, b.material(glm::vec3(0.5f)), 0.5f);
  FixedRandom random(2024u);
  for (int i = 0; i < 40; ++i) {
    const float z = -6.0f - 4.0f * random();
    const float spread = 0.2f * -z;  // inside the 85 mm field of view
    const glm::vec3 center((random() * 2.0f - 1.0f) * spread, (random() * 2.0f - 1.0f) * spread, z);
    b.box(center, glm::vec3(0.004f * -z), b.emitter(12.0f * (0.3f + 0.7f * hueToRgb(random()))));
  }
  b.directionalLight({0.2f, -0.3f, -1.0f}, glm::vec3(1.0f));
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .yfovRad = 2.0 * std::atan(18.0 / 85.0),  // 85 mm, 36 mm square
                             .focusDistanceM = 1.5};
  scene.computeBounds();
  return scene;
}

// Rows of small turned cubes from 1.5 to 8 m before a black sky, focused at 2 m: every row
// nearly sharp (50 mm at f/1.4 on 256 px: CoC 2.1 px at 1.5 m to 4.8 px at 8 m, the sky 6.3),
// each cube a few pixels wide, so an edge pixel is part cube, part sky, and each part must
// blur by its own CoC (the zone around the focus, where one sample a pixel is not enough).
Scene rows() {
  Scene scene;
  scene.name = "builtin:rows";
  SceneBuilder b(scene);
  const float depths[7] = {1.5f, 1.75f, 2.0f, 2.5f, 3.5f, 5.0f, 8.0f};
  for (int row = 0; row < 7; ++row) {
    const float z = depths[row];
    for (int col = 0; col < 9; ++col) {
      const int i = row * 9 + col;
      const glm::vec3 color = 0.2f + 0.8f * hueToRgb(static_cast<float>(i) * 0.137f);
      // Spread across the 50 mm view, each row at its own height; a cube 5 px wide anywhere.
      const glm::vec3 center((static_cast<float>(col) - 4.0f) * 0.08f * z,
                             (static_cast<float>(row) - 3.0f) * 0.07f * z, -z);
      b.box(center, glm::vec3(0.014f * z), b.material(color), 0.6f + 0.9f * static_cast<float>(i));
    }
  }
  b.directionalLight({-0.3f, -0.5f, -1.0f}, glm::vec3(1.2f));
  scene.camera = SceneCamera{.position = {0.0, 0.0, 0.0},
                             .target = {0.0, 0.0, -1.0},
                             .up = {0.0, 1.0, 0.0},
                             .focusDistanceM = 2.0};
  scene.computeBounds();
  return scene;
}

// Nothing at all: for tests of an empty picture.
Scene empty() {
  Scene scene;
  scene.name = "builtin:empty";
  return scene;
}

const std::map<std::string, std::function<Scene()>>& builtins() {
  static const std::map<std::string, std::function<Scene()>> table = {
      {"bokeh", bokeh},   {"cubes", cubes}, {"empty", empty},
      {"fence", fence},   {"glass", glass}, {"foreground", foreground},
      {"lights", lights}, {"plant", plant}, {"rows", rows}};
  return table;
}

}  // namespace

std::vector<std::string> builtinSceneNames() {
  std::vector<std::string> names;
  for (const auto& [name, make] : builtins()) names.push_back("builtin:" + name);
  return names;
}

Scene makeBuiltinScene(const std::string& name) {
  auto it = builtins().find(name);
  if (it == builtins().end()) {
    std::vector<std::string> names;
    for (const auto& [n, make] : builtins()) names.push_back(n);
    throw InputError("builtin:" + name + ": no such built-in scene" + suggestion(name, names) +
                     "; known: " + join(builtinSceneNames(), ", "));
  }
  return it->second();
}

}  // namespace dof
