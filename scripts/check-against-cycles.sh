#!/usr/bin/env bash
# The external check, outside CI: the scenes of scripts/cycles_check/scenes.py rendered by
# Blender Cycles (nobody here wrote it) and by dofgraph, and compared. Writes the renders and
# docs/cycles_check.md. Run after building (scripts/quickstart.sh render).
#
#   scripts/check-against-cycles.sh [--install] [--size PX] [--cycles-samples N]
#                                   [--accumulation-samples N] [--out DIR]
#
# --install installs Debian's blender package where it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
install=0 size=128 cycles_samples=4096 acc_samples=1024 out=out/cycles-check
while (($#)); do
  case "$1" in
    --install) install=1 ;;
    --size) size=$2; shift ;;
    --cycles-samples) cycles_samples=$2; shift ;;
    --accumulation-samples) acc_samples=$2; shift ;;
    --out) out=$2; shift ;;
    *) echo "usage: $0 [--install] [--size PX] [--cycles-samples N] [--accumulation-samples N] [--out DIR]" >&2; exit 2 ;;
  esac
  shift
done
if ! command -v blender >/dev/null; then
  if ((install)); then
    sudo=""
    [ "$(id -u)" = 0 ] || sudo="sudo"
    $sudo apt-get update -q
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends blender
  else
    echo "$0: blender is not installed: run with --install (Debian's blender package)" >&2
    exit 2
  fi
fi
exe=./build/dofgraph
[ -x "$exe" ] || { echo "$0: build first (scripts/quickstart.sh render)" >&2; exit 2; }
mkdir -p "$out"
scenes=$(python3 scripts/cycles_check/scenes.py write "$out")
renderer=$($exe render graphs/pinhole.json --size 8x8 --out "$out/probe.png" --timings | sed -n 's/^GL_RENDERER: //p')
blender_version=$(blender --version 2>/dev/null | head -1)
metric() { $exe compare "$1" "$2" | sed -n 's/^psnr=\([^ ]*\) ssim=\([^ ]*\) .*/\1 \2/p'; }

page=docs/cycles_check.md
cat >"$page" <<HEAD
# The reference against Blender Cycles

Every number in the benchmark is measured against the accumulation graph, so the accumulation
graph is itself measured against a renderer nobody here wrote: $blender_version, Cycles on the
CPU, thin lens with dofgraph's convention (36 mm sensor, horizontal fit, planar focus, f/N,
Blender's blades and rotation), a box pixel filter 1 px wide, no bounces, no denoising. The
scenes are unlit boxes on black (\`scripts/cycles_check/scenes.py\` writes them once for both
renderers: a glTF for dofgraph, boxes built in Blender directly). ${size}², Cycles at
$cycles_samples samples a pixel, the accumulation graph at $acc_samples lens samples (jittered).
PSNR and SSIM on sRGB-encoded values (\`dofgraph compare\`); dofgraph on \`$renderer\`.

Reproduce: \`scripts/check-against-cycles.sh --install --size $size --cycles-samples $cycles_samples --accumulation-samples $acc_samples\`

- **Cycles seed 0 / seed 1**: Cycles against itself with another seed: the pair's own noise.
- **accumulation / Cycles**: the reference against Cycles (seed 0).
- **accumulation seeds**: the accumulation graph against itself with \`accumulation.seed=1\`.
- **ppll / Cycles**, **single layer / Cycles**: the default DOF graph and the single-layer scatter
  graph against Cycles, to see what the approximation loses.

| scene | Cycles seed 0 / seed 1 | accumulation / Cycles | accumulation seeds | ppll / Cycles | single layer / Cycles |
|---|---|---|---|---|---|
HEAD
for scene in $scenes; do
  mapfile -t camera < <(python3 -c "import json,sys; print('\n'.join(json.load(open(sys.argv[1]))['dofgraph_set']))" "$out/$scene.json")
  set_args=()
  for c in "${camera[@]}"; do set_args+=(--set "$c"); done
  for seed in 0 1; do
    blender -b --factory-startup -noaudio --python scripts/cycles_check/render_cycles.py -- \
      "$out/$scene.json" "$out/$scene-cycles-seed$seed.exr" "$size" "$cycles_samples" "$seed" >"$out/$scene-cycles-seed$seed.log" 2>&1
  done
  for seed in 0 1; do
    $exe render graphs/accumulation.json --scene "$out/$scene.gltf" --size "${size}x$size" "${set_args[@]}" \
      --set "accumulation.samples=$acc_samples" --set "accumulation.seed=$seed" \
      --set accumulation.progress=false --out "$out/$scene-accumulation-seed$seed.exr" >/dev/null
  done
  $exe render graphs/ppll_dof.json --scene "$out/$scene.gltf" --size "${size}x$size" "${set_args[@]}" --out "$out/$scene-ppll.exr" >/dev/null
  $exe render graphs/scatter_single_layer.json --scene "$out/$scene.gltf" --size "${size}x$size" "${set_args[@]}" --out "$out/$scene-single.exr" >/dev/null
  cycles="$out/$scene-cycles-seed0.exr"
  row="| $scene"
  for pair in "$cycles $out/$scene-cycles-seed1.exr" "$cycles $out/$scene-accumulation-seed0.exr" \
              "$out/$scene-accumulation-seed0.exr $out/$scene-accumulation-seed1.exr" \
              "$cycles $out/$scene-ppll.exr" "$cycles $out/$scene-single.exr"; do
    read -r psnr ssim < <(metric $pair)
    row+=" | $(printf '%.1f dB, %.4f' "$psnr" "$ssim")"
  done
  echo "$row |" | tee -a "$page"
done
echo "wrote $page and the renders in $out"
