include(GoogleTest)

add_library(dofgraph_test_support STATIC
  support/fake_passes.cpp
  support/gl_environment.cpp
  support/pass_harness.cpp
  support/ppll_stack.cpp
  support/test_scenes.cpp
)
target_include_directories(dofgraph_test_support PUBLIC support)
target_compile_definitions(dofgraph_test_support PUBLIC
  DOFGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DOFGRAPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(dofgraph_test_support PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_test_support PUBLIC dofgraph_core GTest::gtest)

add_executable(dofgraph_tests
  accumulation_pass_test.cpp
  cli_test.cpp
  dof_graphs_test.cpp
  extremes_test.cpp
  gltf_loading_test.cpp
  graph_compiler_test.cpp
  graph_validation_test.cpp
  lens_test.cpp
  metrics_test.cpp
  normalize_pass_test.cpp
  occlusion_pass_test.cpp
  pinhole_render_test.cpp
  plugin_test.cpp
  ppll_build_pass_test.cpp
  ppll_sort_pass_test.cpp
  psf_pass_test.cpp
  splat_pass_test.cpp
)
target_compile_options(dofgraph_tests PRIVATE ${DOFGRAPH_WARNINGS})
# The passes link directly: an OBJECT library's self-registering files reach only its direct users.
target_link_libraries(dofgraph_tests PRIVATE dofgraph_passes dofgraph_test_support PkgConfig::STB GTest::gtest_main)
add_dependencies(dofgraph_tests dofgraph dofgraph_exposure_plugin)
gtest_discover_tests(dofgraph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Plugins that are wrong on purpose, for the loader's error messages.
foreach(plugin no_entry_plugin wrong_version_plugin)
  add_library(${plugin} MODULE plugins/${plugin}.cpp)
  set_target_properties(${plugin} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
                                             CXX_VISIBILITY_PRESET hidden)
  target_include_directories(${plugin} PRIVATE ${CMAKE_SOURCE_DIR}/core)
  add_dependencies(dofgraph_tests ${plugin})
endforeach()

add_test(NAME graph_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_graph_schema.py ${CMAKE_SOURCE_DIR})
