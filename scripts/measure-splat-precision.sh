#!/usr/bin/env bash
# Measures what an rgba16f splat target loses against rgba32f as the largest CoC grows, and
# writes docs/splat_precision.md. builtin:bokeh focused at 30 m: the nearest bright cube has
# the largest CoC, and every CoC scales as 1/N, so one probe at f/1 gives the f-number for
# each largest CoC wanted.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/dofgraph
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
page=docs/splat_precision.md
common="graphs/ppll_dof.json --scene builtin:bokeh --size 512x512 --set camera.focal_length_mm=50 --set camera.focus_distance_m=30"
probe=$($exe render $common --set camera.f_number=1 --out "$tmp/probe.exr" --timings | sed -n 's/^  sort.max_coc_px = //p')
renderer=$($exe render graphs/pinhole.json --size 8x8 --out "$tmp/probe.png" --timings | sed -n 's/^GL_RENDERER: //p')
{
  echo "# rgba16f against rgba32f splat accumulation"
  echo
  echo "The thesis splats into a 16-bit float target and recommends 32-bit alpha for a CoC near"
  echo "128 px. Measured here: \`builtin:bokeh\` (bright points on black) at 512×512, PPLL DOF"
  echo "focused at 30 m (the nearest cubes blur most), the f-number chosen so the largest CoC is"
  echo "the one in the first column (the black sky's CoC is a ninth of it or less)."
  echo "Errors compare the rgba16f render with the rgba32f one: PSNR and max error on"
  echo "sRGB-encoded values (max also in 8-bit steps), and the mean absolute error of linear values."
  echo "Rendered on \`$renderer\` by \`scripts/measure-splat-precision.sh\`."
  echo
  echo "| largest CoC (px) | f-number | PSNR dB | max error | max (8-bit steps) | linear mean abs error |"
  echo "|---:|---:|---:|---:|---:|---:|"
} >"$page"
for coc in 8 16 24 32 64 128 255; do
  fnumber=$(python3 -c "print($probe/$coc)")
  $exe render $common --set camera.f_number="$fnumber" --set splat.format=rgba32f --out "$tmp/full.exr" --timings >"$tmp/full.log"
  $exe render $common --set camera.f_number="$fnumber" --set splat.format=rgba16f --out "$tmp/half.exr" >/dev/null
  measured=$(sed -n 's/^  sort.max_coc_px = //p' "$tmp/full.log")
  read -r psnr max < <($exe compare "$tmp/full.exr" "$tmp/half.exr" | sed 's/psnr=\([^ ]*\) ssim=[^ ]* mae=[^ ]* max=\([^ ]*\)/\1 \2/')
  linear=$($exe compare "$tmp/full.exr" "$tmp/half.exr" --linear | sed 's/.*mae=\([^ ]*\) .*/\1/')
  steps=$(python3 -c "print(round($max*255, 2))")
  printf '| %s | %.3f | %s | %s | %s | %s |\n' "$measured" "$fnumber" "$psnr" "$max" "$steps" "$linear" >>"$page"
done
echo >>"$page"
echo "Only at 8 px did rgba16f stay within one 8-bit step of rgba32f; from 16 px on it is off by" >>"$page"
echo "1.5 to 3.3 steps. So \`splat.format = \"auto\"\` picks rgba16f while the frame's largest CoC is" >>"$page"
echo "at most \`auto_threshold_px\` (8 by default) and rgba32f above it." >>"$page"
echo "wrote $page"
