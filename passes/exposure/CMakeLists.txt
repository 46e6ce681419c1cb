# The sample plugin: the `exposure` pass as a shared library with one C entry point.
# Built inside dofgraph's tree, or alone against an installed one:
#   cmake -S passes/exposure -B build-exposure -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build-exposure
cmake_minimum_required(VERSION 3.25)
project(dofgraph_exposure_plugin LANGUAGES CXX)

if(NOT TARGET dofgraph::core)
  find_package(dofgraph 0.1 REQUIRED)
endif()

add_library(exposure_plugin MODULE exposure_plugin.cpp)
target_compile_features(exposure_plugin PRIVATE cxx_std_20)
set_target_properties(exposure_plugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
# The plugin's shaders are read from its source folder, so an edit shows in the viewer.
target_compile_definitions(exposure_plugin PRIVATE
  EXPOSURE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(exposure_plugin PRIVATE dofgraph::core)
if(DEFINED DOFGRAPH_WARNINGS)
  target_compile_options(exposure_plugin PRIVATE ${DOFGRAPH_WARNINGS})
  set_target_properties(exposure_plugin PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
else()
  target_compile_options(exposure_plugin PRIVATE -Wall -Wextra -Werror)
endif()
