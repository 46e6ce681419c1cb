#!/usr/bin/env bash
# Plugins built outside the tree: installs this build into a temporary prefix, builds the
# sample plugin (passes/exposure) and the example of docs/adding_a_pass.md (examples/vignette)
# as projects of their own against it (find_package(dofgraph)), and renders graphs that load
# them with the installed dofgraph, checking the pixels against values worked by hand.
# Usage: out_of_tree_plugin.sh SOURCE BUILD
set -euo pipefail
src=$1 build=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
dofgraph="$work/prefix/bin/dofgraph"
for plugin in passes/exposure examples/vignette; do
  # Only the plugin's own folder: nothing else of the source tree is on its include path.
  name=$(basename "$plugin")
  cp -r "$src/$plugin" "$work/$name"
  cmake -S "$work/$name" -B "$work/$name/build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_PREFIX_PATH="$work/prefix" >/dev/null
  cmake --build "$work/$name/build" >/dev/null
  listed=$("$dofgraph" passes --plugin "$work/$name/build/${name}_plugin.so")
  grep -q "^$name: (plugin)" <<<"$listed" || { echo "dofgraph passes does not list $name" >&2; exit 1; }
done

cat >"$work/exposure.json" <<'GRAPH'
{"name": "out_of_tree", "plugins": ["exposure/build/exposure_plugin.so"], "scene": "builtin:cubes",
 "passes": [{"name": "forward", "type": "forward"},
            {"name": "brighter", "type": "exposure", "params": {"stops": 1}}],
 "connections": [{"from": "forward.color", "to": "brighter.color"}],
 "outputs": ["brighter.color_out"]}
GRAPH
"$dofgraph" render "$work/exposure.json" --size 48x48 --out "$work/brighter.pfm"
"$dofgraph" render "$src/graphs/pinhole.json" --scene builtin:cubes --size 48x48 \
  --set forward.samples=1 --set forward.supersample=1 --out "$work/plain.pfm"
# The docs' example graph, as the docs run it, on a uniform grey: cos⁴ of the field angle.
"$dofgraph" render "$work/vignette/vignette.json" --scene builtin:empty \
  --set 'background.color=[0.5,0.5,0.5]' --size 48x48 --out "$work/vignette.pfm"

python3 - "$work" <<'PY'
import struct, sys
def read(path):
    data = open(path, 'rb').read()
    kind, size, scale, pixels = data.split(b'\n', 3)
    w, h = map(int, size.split())
    n = w * h * (3 if kind == b'PF' else 1)
    values = struct.unpack(('<' if float(scale) < 0 else '>') + 'f' * n, pixels[:4 * n])
    return w, h, values
work = sys.argv[1]
_, _, a = read(f"{work}/brighter.pfm")
_, _, b = read(f"{work}/plain.pfm")
worst = max(abs(x / 2 - y) for x, y in zip(a, b))
assert max(b) > 0.2 and worst < 1e-5, f"exposure: brightest {max(b)}, worst difference {worst}"
# 50 mm on a 36 mm sensor, 48 px: the focal length is 50·48/36 px. A pixel d px from the centre
# sees the grey 0.5 as 0.5 / (1 + (d/f)²)²; rgba16f holds it to 1 part in 2048.
w, h, v = read(f"{work}/vignette.pfm")
f = 50 * w / 36
worst = 0.0
for y in range(h):
    for x in range(w):
        d2 = (x + 0.5 - w / 2) ** 2 + (y + 0.5 - h / 2) ** 2
        worst = max(worst, abs(v[(y * w + x) * 3] - 0.5 / (1 + d2 / f ** 2) ** 2))
corner = v[0]
assert worst < 5e-4 and corner < 0.33, f"vignette: worst {worst}, corner {corner}"
print(f"out of tree: exposure 2^1 exact to {1e-5}, vignette within {worst:.1e} of cos^4 (corner {corner:.4f})")
PY
