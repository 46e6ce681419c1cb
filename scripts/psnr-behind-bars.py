#!/usr/bin/env python3
"""PSNR (sRGB) of each IMAGE against REFERENCE over the columns of builtin:fence that its bars
and their blur reach (each 1 cm bar at 0.6 m, 50 mm on a 36 mm sensor, widened by half the
bars' CoC either side): where partial occlusion decides what shows (all .pfm, linear).

  scripts/psnr-behind-bars.py REFERENCE.pfm BARS_COC_PX IMAGE.pfm...

docs/benchmark.md has the commands."""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pfm import psnr, read_pfm  # noqa: E402


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    w, h, ref = read_pfm(sys.argv[1])
    coc = float(sys.argv[2])
    pixels_per_m = (0.05 / 0.036) * w / 0.6  # at the bars' depth
    half = 0.005 * pixels_per_m + coc / 2
    centres = [w / 2 + (0.06 * i + 0.013) * pixels_per_m for i in range(-4, 5)]  # scene_builtin.cpp
    columns = [x for x in range(w) if any(abs(x + 0.5 - c) <= half for c in centres)]
    for path in sys.argv[3:]:
        _, _, img = read_pfm(path)
        pixels = [y * w + x for y in range(h) for x in columns]
        print(f"{path}: behind the bars ({len(columns)} of {w} columns) "
              f"psnr={psnr(ref, img, pixels):.2f} dB")


main()
