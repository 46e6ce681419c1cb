#!/usr/bin/env bash
# For a machine with a GPU: one prepared run that builds, finds the hardware EGL device
# (`dofgraph info`), runs the test suite on it, and runs the cost-checks and coc-sweep benches
# there, writing their pages under docs/benchmark/gpu/ with the device named. Exits non-zero,
# having run nothing, where EGL lists no hardware device (a render would take llvmpipe).
#   scripts/gpu-check.sh [BUILD_DIR]   (default build-gpu; deps: scripts/install-deps.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
build="${1:-build-gpu}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build"

info=$("./$build/dofgraph" info)
echo "$info"
device=$(echo "$info" | sed -n 's/^  device \([0-9]*\): hardware.*GL_RENDERER: .*/\1/p' | head -1)
if [ -z "$device" ]; then
  echo "gpu-check: no hardware EGL device with an OpenGL 4.5 core context here" >&2
  exit 1
fi
renderer=$(echo "$info" | sed -n "s/^  device $device: .*GL_RENDERER: //p")
export DOFGRAPH_EGL_DEVICE="$device"
echo "gpu-check: EGL device $device, $renderer"

(cd "$build" && ctest -j"$(nproc)" --output-on-failure)

out=docs/benchmark/gpu
mkdir -p "$out"
for bench in cost_checks coc_sweep; do
  "./$build/dofgraph" bench "bench/$bench.json" --device "$device" --out-dir "$out/$bench" \
    --cache "$build/bench-cache"
done
{
  echo "# Benchmarks on a GPU"
  echo
  echo "Run by \`scripts/gpu-check.sh\` on $(date -u +%Y-%m-%d): EGL device $device, \`$renderer\`."
  echo "The test suite passed on it. Pages: [cost checks](cost_checks/results.md),"
  echo "[cost against blur](coc_sweep/results.md)."
  echo
  echo '```'
  echo "$info"
  echo '```'
} > "$out/README.md"
echo "gpu-check: pages under $out"
