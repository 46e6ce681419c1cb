#!/usr/bin/env python3
"""A BLB-like set from a scene nobody here wrote, and how the fast graphs fare on it.

For BevyDepthOfFieldExample (../shared/assets), seen as its upstream camera sees it: the
all-in-focus image and its disparity, and a stack of five blur amounts (f-numbers) at three
focus planes, the ground truth from the accumulation graph; then the default graph, the gather
and scatter-as-you-gather graphs on the same fifteen lenses, with each one's PSNR against the
ground truth plotted per blur amount.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/focal_stack.py --out-dir out/stack

writes OUT/allfocus.exr, OUT/disparity.exr, OUT/focus_Z/f_N.exr (the ground truth, linear),
OUT/psnr.csv and OUT/psnr.png (docs/python/focal_stack_psnr.png is one). --size and --samples trade time for fidelity.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import dofgraph  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
SCENE = os.path.join(ROOT, "..", "shared", "assets", "BevyDepthOfFieldExample",
                     "DepthOfFieldExample.gltf")
CAMERA = {"camera.position": [0, 4.5, 8.25], "camera.target": [0, 0, 0],
          "camera.focal_length_mm": 100, "camera.overscan_px": 48}
FOCUS_M = [6.0, 8.0, 11.0]
F_NUMBERS = [2.0, 1.0, 0.5, 0.35, 0.25]  # the blur amounts, least to most
FAST = {"default": "ppll_dof.json", "gather": "gather_dof.json", "sayg": "sayg_dof.json"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out-dir", default="out/focal_stack")
    parser.add_argument("--size", type=int, nargs=2, default=[256, 192])
    parser.add_argument("--samples", type=int, default=256, help="ground-truth lens samples")
    args = parser.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    size = tuple(args.size)
    truth = dofgraph.Renderer(os.path.join(ROOT, "graphs", "accumulation.json"), scene=SCENE,
                              size=size, set={**CAMERA, "accumulation.samples": args.samples})
    fast = {name: dofgraph.Renderer(os.path.join(ROOT, "graphs", graph), scene=SCENE, size=size,
                                    set=CAMERA)
            for name, graph in FAST.items()}
    rows = []
    for z in FOCUS_M:
        for n in F_NUMBERS:
            lens = {"camera.focus_distance_m": z, "camera.f_number": n}
            first = not rows
            frame = truth.render(set=lens, aov=["coc"] + (["allfocus", "disparity"] if first else []))
            if first:  # the scene's own buffers, the same for every lens
                dofgraph.write_image(os.path.join(args.out_dir, "allfocus.exr"), frame["allfocus"])
                dofgraph.write_image(os.path.join(args.out_dir, "disparity.exr"),
                                     frame["disparity"])
            stack = os.path.join(args.out_dir, f"focus_{z:g}")
            os.makedirs(stack, exist_ok=True)
            dofgraph.write_image(os.path.join(stack, f"f_{n:g}.exr"), frame["color"])
            blur = float(np.abs(frame["coc"]).mean())
            row = {"focus_m": z, "f_number": n, "mean_coc_px": blur}
            for name, renderer in fast.items():
                # A graph's first output is its picture, whatever its slot is called.
                picture = next(iter(renderer.render(set=lens).values()))
                row[name] = dofgraph.compare(frame["color"], picture)["psnr"]
            rows.append(row)
            print(", ".join(f"{k} {v:.2f}" for k, v in row.items()), flush=True)
    with open(os.path.join(args.out_dir, "psnr.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    figure, axes = plt.subplots(figsize=(7, 4))
    for name in FAST:
        for i, z in enumerate(FOCUS_M):
            mine = [r for r in rows if r["focus_m"] == z]
            axes.plot([r["mean_coc_px"] for r in mine], [r[name] for r in mine],
                      marker="o", color=f"C{list(FAST).index(name)}", alpha=1.0 - 0.25 * i,
                      label=name if i == 0 else None)
    axes.set_xscale("log")
    axes.set_xlabel("mean |CoC| over the frame (px): five f-numbers at each focus plane "
                    f"({', '.join(f'{z:g}' for z in FOCUS_M)} m, darkest first)")
    axes.set_ylabel("PSNR against the accumulation graph (dB)")
    axes.set_title(f"BevyDepthOfFieldExample, {size[0]}x{size[1]}, {args.samples} lens samples")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(args.out_dir, "psnr.png"), dpi=110)
    print("wrote", os.path.join(args.out_dir, "psnr.png"))


if __name__ == "__main__":
    main()
