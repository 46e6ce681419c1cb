#include "overlay.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cstring>

namespace dof::viewer {
namespace {

constexpr float kLineHeight = 12.0f;  // stb_easy_font's advance per line
constexpr float kMargin = 4.0f;

struct Vertex {
  glm::vec2 position;  // framebuffer pixels, y down
  glm::u8vec4 colour;
};

// The font has glyphs for printable ASCII only; anything else shows as '?'.
std::string printable(const std::string& text) {
  std::string out;
  for (unsigned char c : text) {
    if ((c & 0xC0) == 0x80) continue;  // a UTF-8 continuation byte: one '?' per character
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  return out;
}

float textWidth(std::string text) {
  return float(stb_easy_font_width(text.data()));
}

// One line as drawn: its text, and a second column after a tab.
struct Row {
  std::string first;
  std::string second;
};

// Splits columns at tabs; breaks other lines where they would run past `width` pixels (at a
// space where there is one).
std::vector<Row> layOut(const std::vector<std::string>& lines, float width, float scale) {
  std::vector<Row> rows;
  for (const auto& line : lines) {
    if (const size_t tab = line.find('\t'); tab != std::string::npos) {
      rows.push_back({printable(line.substr(0, tab)), printable(line.substr(tab + 1))});
      continue;
    }
    std::string rest = printable(line);
    do {
      size_t fit = rest.size();
      while (fit > 1 && textWidth(rest.substr(0, fit)) * scale > width - 2 * kMargin) --fit;
      if (fit < rest.size()) {
        const size_t space = rest.rfind(' ', fit);
        if (space != std::string::npos && space > 0) fit = space + 1;
      }
      rows.push_back({rest.substr(0, fit), ""});
      rest.erase(0, fit);
    } while (!rest.empty());
  }
  return rows;
}

void addQuad(std::vector<Vertex>& out, glm::vec2 lo, glm::vec2 hi, glm::u8vec4 colour) {
  const Vertex a{lo, colour}, b{{hi.x, lo.y}, colour}, c{hi, colour}, d{{lo.x, hi.y}, colour};
  out.insert(out.end(), {a, b, c, a, c, d});
}

}  // namespace

void Overlay::draw(const std::vector<std::string>& lines, glm::u8vec4 colour, Corner corner,
                   glm::ivec2 framebuffer, float scale) {
  const std::vector<Row> rows = layOut(lines, float(framebuffer.x), scale);
  if (rows.empty()) return;
  const float box = float(rows.size()) * kLineHeight * scale + 2 * kMargin;
  const float top = corner == Corner::TopLeft ? 0.0f : float(framebuffer.y) - box;
  float column = 0.0f, widest = 0.0f;
  for (const auto& row : rows)
    if (!row.second.empty()) column = std::max(column, (textWidth(row.first) + 8.0f) * scale);
  for (const auto& row : rows)
    widest = std::max(widest, row.second.empty() ? textWidth(row.first) * scale
                                                 : column + textWidth(row.second) * scale);

  std::vector<Vertex> vertices;
  addQuad(vertices, {0.0f, top}, {std::min(widest + 2 * kMargin, float(framebuffer.x)), top + box},
          {0, 0, 0, 190});
  // stb_easy_font writes quads of {x, y, z, rgba8}; each becomes two triangles.
  struct FontVertex {
    float x, y, z;
    unsigned char rgba[4];
  };
  std::vector<FontVertex> quads(4096);
  auto addText = [&](std::string text, glm::vec2 origin) {
    unsigned char c[4] = {colour.r, colour.g, colour.b, colour.a};
    const int n = stb_easy_font_print(0.0f, 0.0f, text.data(), c, quads.data(),
                                      static_cast<int>(quads.size() * sizeof(FontVertex)));
    for (int q = 0; q < n; ++q) {
      const FontVertex& lo = quads[size_t(q) * 4];
      const FontVertex& hi = quads[size_t(q) * 4 + 2];
      addQuad(vertices, origin + glm::vec2(lo.x, lo.y) * scale,
              origin + glm::vec2(hi.x, hi.y) * scale, colour);
    }
  };
  for (size_t i = 0; i < rows.size(); ++i) {
    const glm::vec2 origin(kMargin, top + kMargin + float(i) * kLineHeight * scale);
    addText(rows[i].first, origin);
    if (!rows[i].second.empty()) addText(rows[i].second, origin + glm::vec2(column, 0.0f));
  }

  const size_t bytes = vertices.size() * sizeof(Vertex);
  if (bytes > capacity_) {
    vertices_ = createBuffer(bytes);
    capacity_ = bytes;
  }
  glNamedBufferSubData(vertices_.id(), 0, GLsizeiptr(bytes), vertices.data());
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(Vertex));
  glEnableVertexArrayAttrib(vao, 0);
  glVertexArrayAttribFormat(vao, 0, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
  glVertexArrayAttribBinding(vao, 0, 0);
  glEnableVertexArrayAttrib(vao, 1);
  glVertexArrayAttribFormat(vao, 1, 4, GL_UNSIGNED_BYTE, GL_TRUE, offsetof(Vertex, colour));
  glVertexArrayAttribBinding(vao, 1, 0);

  const GLuint program = shaders_.program({"viewer/overlay.vert", "viewer/overlay.frag"});
  glProgramUniform2f(program, glGetUniformLocation(program, "u_framebuffer"), float(framebuffer.x),
                     float(framebuffer.y));
  glUseProgram(program);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
  glBindVertexArray(0);
  glDisable(GL_BLEND);
  glDeleteVertexArrays(1, &vao);
}

}  // namespace dof::viewer
