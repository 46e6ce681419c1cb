#include "forward/forward_params.h"

namespace dof {

std::vector<ParamDecl> forwardParams() {
  return {{.name = "samples",
           .type = ParamType::Int,
           .defaultValue = 1,
           .min = 1.0,
           .max = 16.0,
           .doc = "multisamples a pixel (anti-aliasing), resolved by their mean; "
                  "llvmpipe allows 4"},
          {.name = "supersample",
           .type = ParamType::Int,
           .defaultValue = 1,
           .min = 1.0,
           .max = 2.0,
           .doc = "2: rendered at twice the size (textures too looked up at half a "
                  "pixel's footprint) and box-filtered down; with samples 4, 16 "
                  "samples a pixel"},
          {.name = "part_coc_px",
           .type = ParamType::Float,
           .defaultValue = 0.0,
           .min = 0.0,
           .max = 1024.0,
           .doc = "> 0: also the outputs `part_index` and `parts`: where a pixel's "
                  "samples' CoCs span this many pixels or more, they are parted at the "
                  "span's middle, and the pixel gets a record: the near part's colour "
                  "× coverage and coverage, the mean CoC of each part (for ppll_sort's "
                  "edge_parts), where each lies in the pixel (for splat's "
                  "part_shapes); none outside the anti-aliased box"},
          {.name = "aa_coc_px",
           .type = ParamType::Float,
           .defaultValue = 0.0,
           .min = 0.0,
           .max = 1024.0,
           .doc = "> 0 (with samples or supersample): an input `linear_depth`, and "
                  "the anti-aliased render only over the box of the pixels whose CoC "
                  "is under this (widened by 2 px; the whole frame past half of it), "
                  "one sample a pixel or nothing elsewhere (outside_aa; "
                  "pinhole.aa_pixels)"},
          {.name = "ms_coc_px",
           .type = ParamType::Float,
           .defaultValue = 0.0,
           .min = 0.0,
           .max = 1024.0,
           .doc = "> 0 (with aa_coc_px, samples and supersample 2): multisampled "
                  "only over the box of the pixels whose CoC is under this (widened "
                  "alike; pinhole.ms_pixels), supersampled alone over the rest of the "
                  "aa_coc_px box (16 samples a pixel there, 4 beside it), where it is "
                  "at most half of a box that is not the whole frame"},
          {.name = "tile_px",
           .type = ParamType::Int,
           .defaultValue = 256,
           .min = 8.0,
           .max = 16384.0,
           .doc = "the anti-aliased render is drawn and resolved a tile of this many "
                  "pixels square at a time (pinhole.aa_tiles): its multisampled and "
                  "supersampled targets are a tile, not the frame, at a scene draw a "
                  "tile; where a last tile would be an eighth of one or less (an overscan "
                  "just past a tile), the others are that much larger instead"},
          {.name = "edge_supersample",
           .type = ParamType::Int,
           .defaultValue = 1,
           .min = 1.0,
           .max = 8.0,
           .doc = "4, 6 or 8 (with supersample 2; nothing without samples): the "
                  "pixels of the "
                  "multisampled box on or beside a surface under edge_coc_px (with "
                  "aa_coc_px; any without) whose samples' colours (or the "
                  "neighbours' beside them) stand edge_contrast apart are drawn again "
                  "at this supersample × samples (64 a pixel at 4 × "
                  "4), every other fragment discarded before it is shaded, their colour and "
                  "parts resolved from those (pinhole.edge_pixels): the edges where "
                  "the image is sharp, anti-aliased finely where they need it"},
          {.name = "edge_contrast",
           .type = ParamType::Float,
           .defaultValue = 0.02,
           .min = 0.0,
           .max = 1.0,
           .doc = "with edge_supersample: how far apart (square-root encoded, 0 to 1 "
                  "a channel) a pixel's samples' colours stand to be drawn again"},
          {.name = "edge_coc_px",
           .type = ParamType::Float,
           .defaultValue = 1.0,
           .min = 0.0,
           .max = 1024.0,
           .doc = "with edge_supersample and aa_coc_px: an edge pixel is drawn again "
                  "where it or a neighbour is a surface of a CoC under this"},
          {.name = "outside_aa",
           .type = ParamType::Enum,
           .defaultValue = "one_sample",
           .choices = {"one_sample", "none"},
           .doc = "with aa_coc_px, the pixels outside its box: rendered at one sample, "
                  "or not drawn (colour, alpha and depth zero) for a reader "
                  "that has their colour already (ppll_sort takes its nodes' there)"}};
}

}  // namespace dof
