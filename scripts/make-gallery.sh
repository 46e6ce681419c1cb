#!/usr/bin/env bash
# Renders the pictures of docs/gallery.md and writes that page, each picture with the command
# that made it. Run from the repository root after building (scripts/quickstart.sh render).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/dofgraph
assets=../shared/assets
out=docs/gallery
size=${GALLERY_SIZE:-384x384}
mkdir -p "$out"
page=docs/gallery.md
renderer=$($exe render graphs/pinhole.json --size 8x8 --out /tmp/dofgraph-probe.png --timings | sed -n 's/^GL_RENDERER: //p')

cat >"$page" <<HEAD
# Gallery

The three effects the thesis names, on the built-in scenes and on the scenes in
\`../shared/assets\`: **blur**, **partial occlusion** (the blurred foreground turns see-through at
its edges and shows what is behind it, which the single-layer graph cannot) and **bokeh**
(the aperture's shape, and chromatic aberration, on bright points). Each picture is linear
radiance written as sRGB PNG, $size, rendered on \`$renderer\` by \`scripts/make-gallery.sh\`.

HEAD

shot() {  # shot NAME "caption" ARGS...
  local name=$1 caption=$2
  shift 2
  $exe render "$@" --size "$size" --out "$out/$name.png" >/dev/null
  printf '### %s\n\n![%s](gallery/%s.png)\n\n```\ndofgraph render %s --size %s --out docs/gallery/%s.png\n```\n\n' \
    "$caption" "$name" "$name" "$*" "$size" "$name" >>"$page"
}

shot cubes_pinhole "builtin:cubes, pinhole: every depth sharp" graphs/pinhole.json --scene builtin:cubes
shot cubes_focus_far "builtin:cubes, PPLL DOF focused at 9 m: the near rows blur (thesis Fig. 4.1)" \
  graphs/ppll_dof.json --scene builtin:cubes
shot cubes_focus_near "builtin:cubes, PPLL DOF focused at 2.5 m: the far rows blur" \
  graphs/ppll_dof.json --scene builtin:cubes --set camera.focus_distance_m=2.5
shot bokeh_pinhole "builtin:bokeh, pinhole: small bright cubes from 3 to 12 m" graphs/pinhole.json --scene builtin:bokeh
shot bokeh_hexagon "builtin:bokeh, f/1 focused at 1 m, six blades: hexagonal bokeh, vertices up and down (thesis Fig. 4.2)" \
  graphs/ppll_dof.json --scene builtin:bokeh --set camera.aperture_blades=6
shot bokeh_chromatic "builtin:bokeh, a chromatic-aberration PSF: red, green, blue radii 1, 0.9, 0.8 (thesis Fig. 4.3)" \
  graphs/ppll_dof.json --scene builtin:bokeh --set psf.scale_g=0.9 --set psf.scale_b=0.8
shot bokeh_spherical "builtin:bokeh, a spherical-aberration PSF: bokeh brighter toward the rim" \
  graphs/ppll_dof.json --scene builtin:bokeh --set psf.spherical=0.9
shot plant_ppll "builtin:plant, PPLL DOF focused on the wall: the blurred stems turn see-through and show the wall" \
  graphs/ppll_dof.json --scene builtin:plant
shot plant_single_layer "builtin:plant, single-layer scatter, same camera: the stems blur but hide the wall (no partial occlusion)" \
  graphs/scatter_single_layer.json --scene builtin:plant
shot plant_focus_near "builtin:plant, PPLL DOF focused on the stems at 1.5 m: the wall blurs" \
  graphs/ppll_dof.json --scene builtin:plant --set camera.focus_distance_m=1.5
shot fence_ppll "builtin:fence, PPLL DOF f/1.8 focused on the tiles at 4 m: the 1 cm bars 0.6 m away blur and turn see-through (the dark squares where bar meets rail are an artefact)" \
  graphs/ppll_dof.json --scene builtin:fence --set camera.f_number=1.8
shot fence_single_layer "builtin:fence, single-layer scatter, same camera: the bars blur but hide the tiles behind them" \
  graphs/scatter_single_layer.json --scene builtin:fence --set camera.f_number=1.8
shot fence_reference "builtin:fence, the accumulation-buffer reference (512 lens samples, jittered)" \
  graphs/accumulation.json --scene builtin:fence --set camera.f_number=1.8 --set accumulation.samples=512
shot foreground_ppll "builtin:foreground, PPLL DOF f/1.4 focused at 30 m: everything is in front of the focus; the near-field layer spreads each blurred box past its outline over the backdrop (with splat.near_field=mixed, the thesis, the outlines stay crisp)" \
  graphs/ppll_dof.json --scene builtin:foreground --set camera.f_number=1.4
shot foreground_reference "builtin:foreground, the accumulation-buffer reference: each blurred box spreads half its CoC past its outline" \
  graphs/accumulation.json --scene builtin:foreground --set camera.f_number=1.4 --set accumulation.samples=512
if [ -d "$assets" ]; then
  potted="--scene $assets/PottedPlant02/PottedPlant02.gltf --set camera.position=[0.25,0.55,0.75] --set camera.target=[0,0.35,0] --set camera.focal_length_mm=35"
  shot potted_focus_far "PottedPlant02, focused on the pot (0.85 m): the nearest leaves blur and turn see-through at their edges" \
    graphs/ppll_dof.json $potted --set camera.focus_distance_m=0.85
  shot potted_focus_near "PottedPlant02, focused on the nearest leaves (0.55 m): the pot and far leaves blur" \
    graphs/ppll_dof.json $potted --set camera.focus_distance_m=0.55
  bevy="--scene $assets/BevyDepthOfFieldExample/DepthOfFieldExample.gltf --set camera.position=[0,4.5,8.25] --set camera.target=[0,0,0] --set camera.focal_length_mm=100 --set camera.f_number=0.7 --set camera.aperture_blades=6"
  shot bevy_focus_near "BevyDepthOfFieldExample, 100 mm f/0.7, focused at 7 m (the upstream focus): the far spheres blur into hexagons" \
    graphs/ppll_dof.json $bevy --set camera.focus_distance_m=7
  shot bevy_focus_far "BevyDepthOfFieldExample, focused at 11 m: the near spheres and their emissive spots blur, point-reflected" \
    graphs/ppll_dof.json $bevy --set camera.focus_distance_m=11
fi
echo "wrote $page"
