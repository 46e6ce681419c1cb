cmake_minimum_required(VERSION 3.25)
project(dofgraph VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(DOFGRAPH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DOFGRAPH_FUZZ "Build the libFuzzer targets (clang), with ASan and UBSan" OFF)
if(DOFGRAPH_FUZZ)
  # Everything instrumented for the fuzzers' coverage; the targets themselves add -fsanitize=fuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(DOFGRAPH_SANITIZE ON)
endif()
if(DOFGRAPH_SANITIZE)
  # -fno-sanitize=vptr: the vptr check's type cache lives in the UBSan runtime, unfreed at exit.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(tinyexr REQUIRED)
find_package(CLI11 REQUIRED)
find_package(GTest REQUIRED)

# Warnings are errors in the project's own code only; third-party headers come in as SYSTEM.
set(DOFGRAPH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Werror)
if(DOFGRAPH_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports std::regex and std::function internals as maybe-uninitialized once the
  # sanitizers instrument them: false positives in the standard library's headers.
  list(APPEND DOFGRAPH_WARNINGS -Wno-maybe-uninitialized)
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # At -O3, GCC 12 reports std::string's own inlined memcpy as overlapping (GCC bug 105329).
  list(APPEND DOFGRAPH_WARNINGS -Wno-restrict)
endif()

set(DOFGRAPH_SHADER_DIR "${CMAKE_SOURCE_DIR}/shaders")
set(DOFGRAPH_ASSET_DIR "${CMAKE_SOURCE_DIR}/../shared/assets")

add_subdirectory(core)
add_subdirectory(passes)
add_subdirectory(apps)

enable_testing()
add_subdirectory(tests)

# `cmake --install` puts the program, its shaders, the core library, the headers a pass needs
# and a CMake package under the prefix: find_package(dofgraph) then builds a plugin elsewhere
# (docs/adding_a_pass.md; tests/out_of_tree_plugin.sh proves it).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS dofgraph RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/dofgraph/shaders)
install(DIRECTORY core/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dofgraph
        FILES_MATCHING PATTERN "*.h")
install(TARGETS dofgraph_core EXPORT dofgraphTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
set(DOFGRAPH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/dofgraph)
install(EXPORT dofgraphTargets NAMESPACE dofgraph:: DESTINATION ${DOFGRAPH_CMAKE_DIR})
set_target_properties(dofgraph_core PROPERTIES EXPORT_NAME core)
configure_package_config_file(cmake/dofgraphConfig.cmake.in
  ${CMAKE_BINARY_DIR}/dofgraphConfig.cmake INSTALL_DESTINATION ${DOFGRAPH_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/dofgraphConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/dofgraphConfig.cmake ${CMAKE_BINARY_DIR}/dofgraphConfigVersion.cmake
        DESTINATION ${DOFGRAPH_CMAKE_DIR})
