#!/usr/bin/env bash
# The README's two commands: `scripts/quickstart.sh render` and `scripts/quickstart.sh test`.
# Each installs what is missing, configures and builds; then renders the default graph or runs
# the whole test suite.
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
    ;;
esac
