# The core, in named parts (each folder's README says what it owns and what it may include):
# base < image < gl < lens < scene < graph. tests/check_include_layers.py keeps includes
# running downward only.
add_library(dofgraph_core STATIC
  base/text.cpp
  image/image_io.cpp
  image/metrics.cpp
  gl/context_egl.cpp
  gl/egl_devices.cpp
  gl/shader.cpp
  lens/lens.cpp
  lens/lens_summary.cpp
  scene/gpu_scene.cpp
  scene/scene.cpp
  scene/scene_builtin.cpp
  scene/scene_gltf.cpp
  scene/gltf_materials.cpp
  scene/environment_light.cpp
  scene/autofocus.cpp
  scene/visible_depth.cpp
  scene/view_settings.cpp
  scene/shot.cpp
  graph/aovs.cpp
  graph/executor.cpp
  graph/frame_timer.cpp
  graph/graph.cpp
  graph/graph_dot.cpp
  graph/graph_file.cpp
  graph/params.cpp
  graph/plugin_loader.cpp
  graph/registry.cpp
  graph/renderer.cpp
  graph/resources.cpp
  graph/slot_turned_off.cpp
)
add_library(dofgraph::core ALIAS dofgraph_core)
target_include_directories(dofgraph_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}> $<INSTALL_INTERFACE:include/dofgraph>)
target_compile_definitions(dofgraph_core PRIVATE DOFGRAPH_SHADER_DIR="${DOFGRAPH_SHADER_DIR}")
target_compile_options(dofgraph_core PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_core
  PUBLIC PkgConfig::EPOXY glm::glm nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::EGL PkgConfig::STB TinyGLTF::TinyGLTF tinyexr::tinyexr ${CMAKE_DL_LIBS})
