add_library(dofgraph_core STATIC
  aperture_samples.cpp
  context_egl.cpp
  context_glfw.cpp
  executor.cpp
  gpu_scene.cpp
  graph.cpp
  graph_file.cpp
  image_io.cpp
  lens.cpp
  metrics.cpp
  params.cpp
  plugin_loader.cpp
  psf.cpp
  renderer.cpp
  registry.cpp
  resources.cpp
  scene.cpp
  scene_builtin.cpp
  scene_gltf.cpp
  shader.cpp
  text.cpp
  view_settings.cpp
)
target_include_directories(dofgraph_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(dofgraph_core PRIVATE DOFGRAPH_SHADER_DIR="${DOFGRAPH_SHADER_DIR}")
target_compile_options(dofgraph_core PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_core
  PUBLIC PkgConfig::EPOXY glm::glm nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::EGL PkgConfig::GLFW PkgConfig::STB TinyGLTF::TinyGLTF tinyexr::tinyexr ${CMAKE_DL_LIBS})
