# The vignette pass of docs/adding_a_pass.md: a plugin built outside dofgraph's tree against an
# installed dofgraph.
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<dofgraph's install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(vignette_plugin LANGUAGES CXX)

find_package(dofgraph 0.1 REQUIRED)

add_library(vignette_plugin MODULE vignette_pass.cpp)
target_compile_features(vignette_plugin PRIVATE cxx_std_20)
target_compile_options(vignette_plugin PRIVATE -Wall -Wextra -Werror)
# No "lib" prefix; only dofgraph_plugin_entry is exported.
set_target_properties(vignette_plugin PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
# The plugin reads its shaders from this folder (DofgraphPluginInfo::shader_dir).
target_compile_definitions(vignette_plugin PRIVATE VIGNETTE_SHADER_DIR="${CMAKE_CURRENT_SOURCE_DIR}/shaders")
target_link_libraries(vignette_plugin PRIVATE dofgraph::core)
