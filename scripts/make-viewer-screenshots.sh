#!/usr/bin/env bash
# The README's viewer screenshots, taken by the viewer itself from a scripted session in Xvfb:
# a right click focuses on the wall, H shows the controls, Tab steps to the occlusion map.
# Run from the repository root after building (scripts/quickstart.sh render).
set -euo pipefail
cd "$(dirname "$0")/.."
out=docs/viewer
mkdir -p "$out"
events=$(mktemp)
trap 'rm -f "$events"' EXIT
cat >"$events" <<EVENTS
wait 1
click right 250 300
wait 2
key h
wait 1
screenshot $out/plant_help.png
key h
key Tab
key Tab
key Tab
wait 1
screenshot $out/plant_occlusion.png
quit
EVENTS
xvfb-run -a -s "-screen 0 1024x768x24" ./build/dofgraph view graphs/ppll_dof.json \
  --scene builtin:plant --size 480x360 --events "$events"
