# Built-in passes, one folder a pass type (passes/<type>/), shared helpers in passes/shared/.
# An OBJECT library, so each file's self-registration is linked in.
add_library(dofgraph_passes OBJECT
  accumulation/accumulation_pass.cpp
  accumulation/aperture_samples.cpp
  coc/coc_pass.cpp
  depth/depth_pass.cpp
  field_composite/field_composite_pass.cpp
  gather/gather_pass.cpp
  forward/aa_boxes.cpp
  forward/edge_refine.cpp
  forward/forward_params.cpp
  forward/forward_pass.cpp
  image_splats/image_splats_pass.cpp
  layered/layer_planes.cpp
  layered/layered_pass.cpp
  normalize/normalize_pass.cpp
  occlusion/occlusion_pass.cpp
  ppll_build/ppll_build_pass.cpp
  ppll_sort/ppll_sort_pass.cpp
  psf/psf.cpp
  psf/psf_pass.cpp
  resolve/resolve_pass.cpp
  sayg/sayg_pass.cpp
  shared/aperture_taps.cpp
  shared/coc_tiles.cpp
  shared/visible_coc.cpp
  splat/flat_background.cpp
  splat/splat_pass.cpp
  splat/splat_receivers.cpp
  splat/surface_ends_list.cpp
  splat/pyramid_sources.cpp
  splat/sharp_start.cpp
  splat/sprite_draw.cpp
  splat/sprite_pyramid.cpp
)
target_include_directories(dofgraph_passes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dofgraph_passes PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_passes PUBLIC dofgraph_core)

# The sample plugin builds here and, unchanged, as a project of its own against an installed
# dofgraph (docs/adding_a_pass.md).
add_subdirectory(exposure)
