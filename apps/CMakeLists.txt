# The viewer's parts, a library of their own so the tests reach them too.
add_library(dofgraph_viewer STATIC
  viewer/camera_controls.cpp
  viewer/controls.cpp
  viewer/event_script.cpp
  viewer/file_watcher.cpp
  viewer/overlay.cpp
  viewer/resource_view.cpp
  viewer/title.cpp
  viewer/viewer.cpp
  viewer/viewer_display.cpp
  viewer/viewer_input.cpp
  viewer/viewer_runs.cpp
  viewer/viewer_shot.cpp
  viewer/window_context.cpp
)
target_include_directories(dofgraph_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(dofgraph_viewer PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph_viewer PUBLIC dofgraph_core PRIVATE PkgConfig::GLFW PkgConfig::STB)

add_executable(dofgraph dofgraph.cpp bench.cpp bench_file.cpp bench_report.cpp cli_support.cpp memory_check.cpp
                        dataset_command.cpp dataset_spec.cpp device_info.cpp plot.cpp
                        reference_cache.cpp render_command.cpp shot_command.cpp spec_fields.cpp)
# Where a dataset spec's default graph (the accumulation graph) is found.
target_compile_definitions(dofgraph PRIVATE DOFGRAPH_GRAPH_DIR="${CMAKE_SOURCE_DIR}/graphs")
target_compile_options(dofgraph PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph PRIVATE dofgraph_passes dofgraph_viewer dofgraph_core CLI11::CLI11 PkgConfig::STB)
set_target_properties(dofgraph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The Python module (docs/python.md): build/python/dofgraph*.so, for Debian's python3 (whose
# numpy and pytest the set-up installs), whatever other python3 comes first on the PATH. Not
# under the sanitizers: the interpreter that loads it is not instrumented.
set(DOFGRAPH_PYTHON /usr/bin/python3 CACHE FILEPATH "the Python the module is built for")
set(PYTHON_EXECUTABLE ${DOFGRAPH_PYTHON})
find_package(pybind11 CONFIG QUIET)
if(pybind11_FOUND AND NOT DOFGRAPH_SANITIZE)
  pybind11_add_module(dofgraph_python python/dofgraph_module.cpp)
  target_compile_options(dofgraph_python PRIVATE ${DOFGRAPH_WARNINGS})
  target_link_libraries(dofgraph_python PRIVATE dofgraph_passes dofgraph_core)
  # A package: build/python/dofgraph/__init__.py over the extension _dofgraph.
  set_target_properties(dofgraph_python PROPERTIES OUTPUT_NAME _dofgraph
                                                   LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/dofgraph)
  set(DOFGRAPH_PYTHON_VERSION "${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}")
  configure_file(python/__init__.py.in ${CMAKE_BINARY_DIR}/python/dofgraph/__init__.py @ONLY)
endif()
