include(GoogleTest)

add_library(dofgraph_test_support STATIC
  support/fake_passes.cpp
  support/gl_environment.cpp
  support/pass_harness.cpp
  support/ppll_stack.cpp
  support/render_helpers.cpp
  support/run_command.cpp
  support/test_scenes.cpp
)
target_include_directories(dofgraph_test_support PUBLIC support ${CMAKE_SOURCE_DIR}/passes)
target_compile_definitions(dofgraph_test_support PUBLIC
  DOFGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DOFGRAPH_BINARY_DIR="${CMAKE_BINARY_DIR}")
target_compile_options(dofgraph_test_support PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_test_support PUBLIC dofgraph_core GTest::gtest)

add_executable(dofgraph_tests
  builtin_scenes_test.cpp
  camera_controls_test.cpp
  cli_test.cpp
  dof_graphs_test.cpp
  event_script_test.cpp
  extremes_test.cpp
  file_watcher_test.cpp
  gltf_loading_test.cpp
  graph_compiler_test.cpp
  graph_validation_test.cpp
  pass_internals_test.cpp
  lens_test.cpp
  overscan_test.cpp
  pbr_shading_test.cpp
  metrics_test.cpp
  pinhole_render_test.cpp
  plugin_test.cpp
  resource_view_test.cpp
  scene_camera_test.cpp
  visible_depth_test.cpp
  shader_library_test.cpp
  egl_devices_test.cpp
  title_test.cpp
  transparency_test.cpp
  # One suite a pass type, named after it (passes/<type>/, shaders/<type>/).
  shot_test.cpp
  passes/accumulation_test.cpp
  passes/coc_test.cpp
  passes/depth_test.cpp
  passes/exposure_test.cpp
  passes/field_composite_test.cpp
  passes/forward_test.cpp
  passes/gather_test.cpp
  passes/image_splats_test.cpp
  passes/layered_test.cpp
  passes/normalize_test.cpp
  passes/occlusion_test.cpp
  passes/ppll_build_test.cpp
  passes/ppll_sort_test.cpp
  passes/psf_test.cpp
  passes/resolve_test.cpp
  passes/sayg_test.cpp
  passes/splat_test.cpp
  passes/splat_pyramid_test.cpp
  bokeh_highlights_test.cpp
  focus_zone_test.cpp
)
target_compile_options(dofgraph_tests PRIVATE ${DOFGRAPH_WARNINGS})
# The passes link directly: an OBJECT library's self-registering files reach only its direct users.
target_link_libraries(dofgraph_tests PRIVATE dofgraph_passes dofgraph_viewer dofgraph_test_support PkgConfig::STB PkgConfig::GLFW GTest::gtest_main)
add_dependencies(dofgraph_tests dofgraph exposure_plugin)
gtest_discover_tests(dofgraph_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# Plugins that are wrong on purpose, for the loader's error messages.
foreach(plugin no_entry_plugin wrong_version_plugin missing_shaders_plugin)
  add_library(${plugin} MODULE plugins/${plugin}.cpp)
  set_target_properties(${plugin} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins
                                             CXX_VISIBILITY_PRESET hidden)
  target_link_libraries(${plugin} PRIVATE dofgraph_core)
  add_dependencies(dofgraph_tests ${plugin})
endforeach()

# Includes run downward only: base < image < gl < lens < scene < graph < passes < apps.
add_test(NAME include_layers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_include_layers.py ${CMAKE_SOURCE_DIR})
# A plugin built outside the tree against an installed dofgraph, and rendered with it.
add_test(NAME out_of_tree_plugin
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(out_of_tree_plugin PROPERTIES TIMEOUT 300)
add_test(NAME graph_schema COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/validate_graph_schema.py ${CMAKE_SOURCE_DIR})

# Fuzzers (clang, libFuzzer, AddressSanitizer and UndefinedBehaviorSanitizer): configure a
# separate build with -DDOFGRAPH_FUZZ=ON and CXX=clang++. Each runs for DOFGRAPH_FUZZ_SECONDS.
if(DOFGRAPH_FUZZ)
  set(DOFGRAPH_FUZZ_SECONDS 60 CACHE STRING "seconds each fuzzer runs under ctest")
  foreach(fuzzer graph_file gltf)
    add_executable(${fuzzer}_fuzzer fuzz/${fuzzer}_fuzzer.cpp)
    target_compile_options(${fuzzer}_fuzzer PRIVATE ${DOFGRAPH_WARNINGS} -fsanitize=fuzzer)
    target_link_options(${fuzzer}_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${fuzzer}_fuzzer PRIVATE dofgraph_passes dofgraph_core)
    # New inputs go to a scratch corpus in the build tree; the checked-in one only seeds it.
    add_test(NAME fuzz_${fuzzer}
             COMMAND sh -c "mkdir -p corpus-${fuzzer} && exec $<TARGET_FILE:${fuzzer}_fuzzer> -max_total_time=${DOFGRAPH_FUZZ_SECONDS} -rss_limit_mb=4096 -print_final_stats=1 corpus-${fuzzer} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${fuzzer}"
             WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
    set_tests_properties(fuzz_${fuzzer} PROPERTIES TIMEOUT 600 LABELS fuzz)
  endforeach()
endif()

# The window context and the viewer need an X server: each test runs in an Xvfb of its own.
set(DOFGRAPH_XVFB xvfb-run -a -s "-screen 0 640x480x24")
add_executable(dofgraph_window_tests window_context_test.cpp viewer_test.cpp)
target_compile_options(dofgraph_window_tests PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_window_tests PRIVATE dofgraph_passes dofgraph_viewer dofgraph_test_support PkgConfig::STB GTest::gtest_main)
add_dependencies(dofgraph_window_tests dofgraph)
set_target_properties(dofgraph_window_tests PROPERTIES CROSSCOMPILING_EMULATOR "${DOFGRAPH_XVFB}")
gtest_discover_tests(dofgraph_window_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS window)

# The Python module's tests, with Debian's pytest, where the module is built.
if(TARGET dofgraph_python)
  add_test(NAME python_module
           COMMAND ${DOFGRAPH_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_BINARY_DIR}/python;DOFGRAPH_SOURCE_DIR=${CMAKE_SOURCE_DIR};DOFGRAPH_BINARY_DIR=${CMAKE_BINARY_DIR}"
    TIMEOUT 300)
  add_dependencies(dofgraph_tests dofgraph_python)
endif()

# dofgraph dataset: three shards under GNU parallel equal one run byte for byte, and resume.
add_test(NAME dataset_shards
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dataset_shards.sh $<TARGET_FILE:dofgraph>
                 ${CMAKE_SOURCE_DIR}/examples/dataset/tiny.json ${CMAKE_BINARY_DIR}/test-scratch/dataset-shards)
