#!/usr/bin/env bash
# The README's two commands: `scripts/quickstart.sh render` and `scripts/quickstart.sh test`.
# Each installs what is missing, configures and builds; then renders the default graph, or runs
# the whole test suite, again under ASan and UBSan, and the fuzzers for a bounded time.
set -euo pipefail
cd "$(dirname "$0")/.."
what="${1:-}"
case "$what" in render | test) ;; *) echo "usage: $0 render|test" >&2; exit 2 ;; esac

scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo
cmake --build build

default_graph=graphs/pinhole.json
[ -f graphs/ppll_dof.json ] && default_graph=graphs/ppll_dof.json
case "$what" in
  render)
    name=$(basename "$default_graph" .json)
    ./build/dofgraph render "$default_graph" --scene builtin:cubes --size 512x512 --out "out/$name.png"
    ;;
  test)
    ctest --test-dir build --output-on-failure -j 2
    # The whole suite again under AddressSanitizer and UndefinedBehaviorSanitizer. Leaks are not
    # checked here: the GL stack is uninstrumented and its allocations cannot be unwound to an
    # owner; the fuzzers below check the parser and loader for leaks, with no GL loaded.
    cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDOFGRAPH_SANITIZE=ON
    cmake --build build-asan
    ASAN_OPTIONS=detect_leaks=0:strict_string_checks=1:check_initialization_order=1 \
      UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      ctest --test-dir build-asan --output-on-failure -j 2
    # The fuzzers (clang's libFuzzer with ASan, LeakSanitizer and UBSan), each for a bounded time.
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDOFGRAPH_FUZZ=ON
    cmake --build build-fuzz --target graph_file_fuzzer gltf_fuzzer
    ASAN_OPTIONS=detect_leaks=1 ctest --test-dir build-fuzz -L fuzz --output-on-failure
    ;;
esac
