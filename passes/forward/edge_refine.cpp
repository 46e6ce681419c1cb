#include "forward/edge_refine.h"

#include "lens/lens_uniforms.h"
#include "shared/pinhole_render.h"

namespace dof {
namespace {

// The fine tiles a tile's edge pixels are drawn again in, up to 8 × 8 of them (at most a
// quarter of a tile's side or of the multisampled target's a side); a count of their edge
// pixels and the box of those each (forward/edge_mask.comp).
constexpr int kEdgeTilePx = 64;
constexpr int kEdgeTilesAcross = 8;
struct EdgeTiles {
  uint32_t counts[kEdgeTilesAcross * kEdgeTilesAcross];
  glm::ivec4 boxes[kEdgeTilesAcross * kEdgeTilesAcross];  // least x, y, greatest x, y
};

// The mask of the tile's edge pixels and the box of those of each fine tile, read back.
EdgeTiles findEdges(PassContext& ctx, const EdgeRefineSettings& settings, PixelBox tile,
                    PixelBox region, PixelBox msRegion, glm::ivec2 finePx, glm::ivec2 across) {
  const GLuint fineTiles = ctx.resource("edge_tiles").id();
  EdgeTiles found{};
  for (glm::ivec4& box : found.boxes) box = {1 << 30, 1 << 30, -1, -1};
  glNamedBufferSubData(fineTiles, 0, sizeof(found), &found);
  const GLuint mask = ctx.program({"forward/edge_mask.comp"});
  glProgramUniform4i(mask, uniformLocation(mask, "u_box"), msRegion.lo.x, msRegion.lo.y,
                     msRegion.hi.x, msRegion.hi.y);
  glProgramUniform4i(mask, uniformLocation(mask, "u_drawn"), region.lo.x, region.lo.y, region.hi.x,
                     region.hi.y);
  glProgramUniform1i(mask, uniformLocation(mask, "u_supersample"), settings.supersample);
  const glm::ivec2 origin = tile.lo * settings.supersample;
  glProgramUniform2i(mask, uniformLocation(mask, "u_sampleOrigin"), origin.x, origin.y);
  glProgramUniform2i(mask, uniformLocation(mask, "u_tileLo"), tile.lo.x, tile.lo.y);
  glProgramUniform2i(mask, uniformLocation(mask, "u_fineTilePx"), finePx.x, finePx.y);
  glProgramUniform2i(mask, uniformLocation(mask, "u_fineTiles"), across.x, across.y);
  glProgramUniform1f(mask, uniformLocation(mask, "u_contrast"), settings.contrast);
  glProgramUniform1i(mask, uniformLocation(mask, "u_limitToSharp"), settings.limitToSharp);
  glProgramUniform1f(mask, uniformLocation(mask, "u_sharpCocPx"), settings.sharpCocPx);
  setLensUniforms(mask, ctx.lens(), 1e30);
  glBindTextureUnit(1, settings.limitToSharp ? ctx.resource("linear_depth").id() : 0);
  glBindTextureUnit(0, ctx.resource("ss_color").id());
  glBindImageTexture(0, ctx.resource("edges").id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32UI);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, fineTiles);
  glUseProgram(mask);
  glDispatchCompute((msRegion.size().x + 7) / 8, (msRegion.size().y + 7) / 8, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_TEXTURE_FETCH_BARRIER_BIT);
  glGetNamedBufferSubData(fineTiles, 0, sizeof(found), &found);
  return found;
}

// The render of the edge pixels of `box` at edge_supersample into the multisampled targets,
// which start at fine texel `origin` of the fine image `fineImage` (nothing else shaded; the
// tile's edge mask from pixel `tileLo`).
void drawEdgePixels(PassContext& ctx, int edgeSupersample, PixelBox box, glm::ivec2 tileLo,
                    glm::ivec2 origin, glm::ivec2 fineImage) {
  const Resource& color = ctx.resource("ms_color");
  const PixelBox local = box.scaled(edgeSupersample).shifted(-origin);
  glEnable(GL_SCISSOR_TEST);
  glScissor(local.lo.x, local.lo.y, local.size().x, local.size().y);
  renderPinhole(
      ctx, viewUniformsFor(ctx.camera(), fineImage), color.id(), ctx.resource("ms_depth").id(),
      fineImage,
      {origin, {color.width, color.height}, ctx.resource("edges").id(), edgeSupersample, tileLo});
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace

void addEdgeRefineSlots(std::vector<SlotDecl>& slots, int tilePx) {
  slots.push_back(SlotDecl::textureInternal(
      "edges", Format::R32UI,
      "1 where a pixel of a tile's multisampled box shows an edge among its samples "
      "(edge_mask.comp), drawn again at edge_supersample",
      TextureSize::ofOutput(1).tileOf(tilePx)));
  slots.push_back(SlotDecl::bufferInternal(
      "edge_tiles", BufferSize::fixed(sizeof(EdgeTiles)),
      "the count and the box of the edge pixels of each fine tile of a tile, read back"));
}

double refineEdges(PassContext& ctx, const EdgeRefineSettings& settings, PixelBox tile,
                   PixelBox region, PixelBox msRegion, const EdgeResolve& resolve) {
  // Fine tiles small enough that the render's scissor, the box of their edge pixels, leaves
  // out most of what has none (each one more draw of the scene), and each within the targets
  // (as many texels as the tile's at its supersample).
  const Resource& target = ctx.resource("ms_color");
  const glm::ivec2 texels(target.width, target.height), extent = texels / settings.supersample;
  const glm::ivec2 finePx = glm::min(
      glm::max(glm::ivec2(kEdgeTilePx), (extent + kEdgeTilesAcross - 1) / kEdgeTilesAcross),
      texels / settings.edgeSupersample);
  const glm::ivec2 across = (extent + finePx - 1) / finePx;
  const EdgeTiles found = findEdges(ctx, settings, tile, region, msRegion, finePx, across);
  const glm::ivec2 fineImage = ctx.outputSize() * settings.edgeSupersample;
  double drawn = 0;
  for (int i = 0; i < across.x * across.y; ++i) {
    if (found.counts[i] == 0) continue;
    drawn += found.counts[i];
    const glm::ivec4 b = found.boxes[i];
    const PixelBox box{{b.x, b.y}, glm::ivec2(b.z, b.w) + 1};
    const glm::ivec2 fineOrigin = box.lo * settings.edgeSupersample;
    drawEdgePixels(ctx, settings.edgeSupersample, box, tile.lo, fineOrigin, fineImage);
    // llvmpipe (Mesa 22.3) lets the compute resolve sample the multisampled target before the
    // draw into it is done: two frames alike differed by 0.004 where the wait is not.
    glFinish();
    resolve(box, fineOrigin, tile.lo);
  }
  return drawn;
}

}  // namespace dof
