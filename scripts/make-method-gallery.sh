#!/usr/bin/env bash
# Renders docs/method_gallery.md: each depth-of-field method's typical artefact beside the
# accumulation-buffer reference, with the command that made each picture and its PSNR against
# the reference (dofgraph compare, on sRGB values). Run from the repository root after building.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/dofgraph
out=docs/gallery/methods
size=${GALLERY_SIZE:-320x320}
samples=${GALLERY_REFERENCE_SAMPLES:-512}
mkdir -p "$out"
page=docs/method_gallery.md
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
renderer=$($exe render graphs/pinhole.json --size 8x8 --out "$scratch/probe.png" --timings | sed -n 's/^GL_RENDERER: //p')

cat >"$page" <<HEAD
# The methods' artefacts

Each method's typical artefact beside the accumulation-buffer reference ($samples jittered lens
samples), $size, rendered on \`$renderer\` by \`scripts/make-method-gallery.sh\`. Under each
picture: the command that made it and its PSNR against the reference (sRGB values). What the
methods are: [pipeline.md](pipeline.md#the-gather-methods-gather_dof-sayg_dof-layered_dof); what
they cost: [gather_methods.md](gather_methods.md).

HEAD

# case NAME "what to look at" ARGS... : the reference, then one picture a graph in $graphs.
case_() {
  local name=$1 caption=$2
  shift 2
  printf '## %s\n\n' "$caption" >>"$page"
  $exe render graphs/accumulation.json "$@" --set accumulation.samples=$samples --size "$size" \
    --out "$scratch/$name-reference.pfm" >/dev/null
  $exe render graphs/accumulation.json "$@" --set accumulation.samples=$samples --size "$size" \
    --out "$out/$name-reference.png" >/dev/null
  printf '| reference |' >>"$page"
  for g in $graphs; do printf ' %s |' "${g%_dof}" >>"$page"; done
  printf '\n|---|' >>"$page"
  for g in $graphs; do printf -- '---|' >>"$page"; done
  printf '\n| ![reference](gallery/methods/%s-reference.png) |' "$name" >>"$page"
  local notes=""
  for g in $graphs; do
    $exe render "graphs/$g.json" "$@" --size "$size" --out "$scratch/$name-$g.pfm" >/dev/null
    $exe render "graphs/$g.json" "$@" --size "$size" --out "$out/$name-$g.png" >/dev/null
    local psnr
    psnr=$($exe compare "$scratch/$name-reference.pfm" "$scratch/$name-$g.pfm" |
      sed -n 's/^psnr=\([0-9.inf]*\).*/\1/p')
    printf ' ![%s](gallery/methods/%s-%s.png) |' "$g" "$name" "$g" >>"$page"
    notes+="- ${g%_dof}: $psnr dB: \`dofgraph render graphs/$g.json $* --size $size --out $out/$name-$g.png\`"$'\n'
  done
  printf '\n\n%s\nReference: `dofgraph render graphs/accumulation.json %s --set accumulation.samples=%s --size %s --out %s`\n\n' \
    "$notes" "$*" "$samples" "$size" "$out/$name-reference.png" >>"$page"
}

graphs="gather_dof sayg_dof layered_dof"
case_ halos "Halos: a blurred background glows around sharper things before it (cubes at f/0.25: mip texels mixing a cube and the sky carry their mean CoC)" \
  --scene builtin:cubes --set camera.f_number=0.25
graphs="gather_dof sayg_dof ppll_dof"
case_ leak "Leaking: cubes in focus at 2.5 m (f/0.5) before blurred far rows and the sky; both gathers spread a glow of the sharp near cubes over the blurred sky around them (a coarse texel carries a cube's colour with a CoC wider than its own), the PPLL splats each pixel with its own CoC" \
  --scene builtin:cubes --set camera.focus_distance_m=2.5 --set camera.f_number=0.5
graphs="sayg_dof gather_dof scatter_single_layer"
case_ silhouette "A hard near-field silhouette: everything in front of the focus (f/1.4, focused at 30 m); single-layer scatter averages the foreground's spread away, sayg keeps some of it" \
  --scene builtin:foreground --set camera.f_number=1.4
graphs="layered_dof gather_dof ppll_dof"
case_ seams "Layer seams and what a foreground hides: 1 cm bars at 0.6 m before tiles in focus (f/1.8); the layers and the gather guess the tiles behind the bars from their neighbours, the PPLL keeps them" \
  --scene builtin:fence --set camera.f_number=1.8
case_ stems "Thin blurred stems before a wall in focus: the layers leave an outline where a stem's layer meets the wall's hole" \
  --scene builtin:plant
echo "wrote $page"
