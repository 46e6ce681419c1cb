add_executable(dofgraph dofgraph.cpp bench.cpp cli_support.cpp plot.cpp)
target_compile_options(dofgraph PRIVATE ${DOFGRAPH_WARNINGS})
target_link_libraries(dofgraph PRIVATE dofgraph_passes dofgraph_core CLI11::CLI11 PkgConfig::STB)
set_target_properties(dofgraph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
