#!/usr/bin/env bash
# Renders the pictures of docs/scene_gallery.md (the glTF scenes of ../shared/assets as their
# authors made them: PBR under the HDR sky, highlights as bokeh, glass, the asset's own camera)
# and writes that page, each picture with the command that made it. Run from the repository root
# after building (scripts/quickstart.sh render).
set -euo pipefail
cd "$(dirname "$0")/.."
exe=./build/dofgraph
assets=../shared/assets
out=docs/gallery/scenes
size=${GALLERY_SIZE:-384x384}
[ -d "$assets" ] || { echo "no $assets beside the project" >&2; exit 1; }
mkdir -p "$out"
page=docs/scene_gallery.md
renderer=$($exe render graphs/pinhole.json --size 8x8 --out /tmp/dofgraph-probe.png --timings | sed -n 's/^GL_RENDERER: //p')
sky="--set background.environment=$assets/EnvArtistWorkshopHDRI/artist_workshop_1k.hdr"

cat >"$page" <<HEAD
# Scene gallery

The scenes of \`../shared/assets\` shaded as glTF means them: the metallic-roughness BRDF lit by
the punctual lights and by the HDR environment (pre-filtered specular, harmonic irradiance), so
metals reflect the sky and bright highlights become bokeh; BLEND and transmissive glass
see-through in every graph; an asset's own camera framing it as authored, focused by what the
centre ray meets. Linear radiance written as sRGB PNG, $size, rendered on \`$renderer\` by
\`scripts/make-scene-gallery.sh\`. References are the accumulation buffer (256 lens samples).

HEAD

shot() {  # shot NAME "caption" ARGS...
  local name=$1 caption=$2
  shift 2
  $exe render "$@" --size "$size" --out "$out/$name.png" >/dev/null 2>&1
  printf '### %s\n\n![%s](gallery/scenes/%s.png)\n\n```\ndofgraph render %s --size %s --out docs/gallery/scenes/%s.png\n```\n\n' \
    "$caption" "$name" "$name" "$*" "$size" "$name" >>"$page"
}

spheres="--scene $assets/MetalRoughSpheresNoTextures/MetalRoughSpheresNoTextures.gltf"
shot spheres_sky "MetalRoughSpheresNoTextures, pinhole, no camera in the file: framed from a three-quarter view; metal (top rows) to dielectric, smooth (left) to rough: the smooth metals mirror the workshop, the rough ones blur it" \
  graphs/pinhole.json $spheres $sky
shot spheres_uniform_sky "The same without the environment: a uniform white sky (background.ambient=1), as a white furnace: every dielectric at its albedo, every metal at its F0" \
  graphs/pinhole.json $spheres --set background.ambient=1
bevy="--scene $assets/BevyDepthOfFieldExample/DepthOfFieldExample.gltf --set camera.position=[0,4.5,8.25] --set camera.target=[0,0,0] --set camera.focal_length_mm=100 --set camera.exposure_ev=-0.5 $sky"
shot bevy_pbr "BevyDepthOfFieldExample, pinhole, under the workshop sky and the file's directional light: highlights on the spheres, the emissive lava at strength 20" \
  graphs/pinhole.json $bevy
shot bevy_highlights_ppll "Its highlights as bokeh: PPLL, f/1.4, six blades, focused at 3 m; the far spheres' highlights and the lava spread into hexagons" \
  graphs/ppll_dof.json $bevy --set camera.f_number=1.4 --set camera.aperture_blades=6 --set camera.focus_distance_m=3
shot bevy_highlights_reference "The reference for the picture above" \
  graphs/accumulation.json $bevy --set camera.f_number=1.4 --set camera.aperture_blades=6 --set camera.focus_distance_m=3 --set accumulation.samples=256
potted="--scene $assets/PottedPlant02/PottedPlant02.gltf --set camera.position=[0.25,0.55,0.75] --set camera.target=[0,0.35,0] --set camera.focal_length_mm=35 $sky"
shot potted_pbr "PottedPlant02 under the sky, PPLL f/1.4 focused at 0.55 m: the room behind blurs, the leaves keep their sheen" \
  graphs/ppll_dof.json $potted --set camera.f_number=1.4 --set camera.focus_distance_m=0.55
transmission="--scene $assets/TransmissionTest/TransmissionTest.gltf"
shot transmission_authored "TransmissionTest through its own camera (yfov 0.60 rad: 57.9 mm), PPLL f/2, focus from the centre ray (1.77 m): the transmissive spheres tint the checker behind them (thin-walled, no refraction)" \
  graphs/ppll_dof.json $transmission --set camera.f_number=2
shot transmission_reference "The reference for the picture above" \
  graphs/accumulation.json $transmission --set camera.f_number=2 --set accumulation.samples=256
shot alpha_blend "AlphaBlendModeTest, framed, PPLL f/1.4 focused on the centre: the BLEND panels see-through, MASK cut, OPAQUE solid" \
  graphs/ppll_dof.json --scene "$assets/AlphaBlendModeTest/AlphaBlendModeTest.gltf" --set camera.f_number=1.4
shot glass_ppll "builtin:glass, PPLL f/1: a blue BLEND pane before the focus, blurred and see-through; an amber transmissive pane behind the boxes, blurred with the wall it shows" \
  graphs/ppll_dof.json --scene builtin:glass
shot glass_reference "The reference for the picture above" \
  graphs/accumulation.json --scene builtin:glass --set accumulation.samples=256
echo "wrote $page"
