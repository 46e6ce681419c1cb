# Built-in passes: an OBJECT library, so each file's self-registration is linked in.
add_library(dofgraph_passes OBJECT
  accumulation_pass.cpp
  depth_pass.cpp
  forward_pass.cpp
  image_splats_pass.cpp
  normalize_pass.cpp
  occlusion_pass.cpp
  ppll_build_pass.cpp
  ppll_sort_pass.cpp
  psf_pass.cpp
  splat_pass.cpp
)
target_compile_options(dofgraph_passes PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_passes PUBLIC dofgraph_core)

# The sample plugin: a shared library with one C entry point (core/plugin_api.h).
add_library(dofgraph_exposure_plugin MODULE exposure_plugin/exposure_plugin.cpp)
set_target_properties(dofgraph_exposure_plugin PROPERTIES
  PREFIX "" OUTPUT_NAME exposure_plugin
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
  CXX_VISIBILITY_PRESET hidden)
target_include_directories(dofgraph_exposure_plugin PRIVATE ${CMAKE_SOURCE_DIR}/core)
target_compile_options(dofgraph_exposure_plugin PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_exposure_plugin PRIVATE PkgConfig::EPOXY glm::glm nlohmann_json::nlohmann_json)
