#!/usr/bin/env python3
"""PSNR (sRGB) of IMAGE against REFERENCE over the pixels in focus: those whose CoC is under
1 px with no pixel of CoC >= 1 px within half the largest CoC (a square window), from the
planar depth DEPTH (all three .pfm, linear). The CoC is the thin lens' A·f/Zf·W/S·|1 − Zf/z|,
given by its value at infinity (dofgraph lens prints it) and the focus distance.

  scripts/psnr-in-focus.py DEPTH.pfm REFERENCE.pfm IMAGE.pfm FOCUS_M COC_AT_INFINITY_PX LARGEST_COC_PX

DEPTH: a graph whose output is depth.linear_depth; REFERENCE: the anti-aliased pinhole
(graphs/accumulation.json at camera.f_number=1e6); docs/benchmark.md has the commands."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pfm import psnr, read_pfm  # noqa: E402


def dilate(mask, w, h, r):
    """Square max filter of radius r, rows then columns, by prefix sums."""
    def line(values):
        pre = [0]
        for v in values:
            pre.append(pre[-1] + v)
        n = len(values)
        return [1 if pre[min(n, i + r + 1)] - pre[max(0, i - r)] > 0 else 0 for i in range(n)]
    rows = [v for y in range(h) for v in line(mask[y * w:(y + 1) * w])]
    cols = [line([rows[y * w + x] for y in range(h)]) for x in range(w)]
    return [cols[x][y] for y in range(h) for x in range(w)]


def main():
    if len(sys.argv) != 7:
        sys.exit(__doc__)
    w, h, depth = read_pfm(sys.argv[1])
    _, _, ref = read_pfm(sys.argv[2])
    _, _, img = read_pfm(sys.argv[3])
    focus, coc_inf = float(sys.argv[4]), float(sys.argv[5])
    radius = int(math.ceil(float(sys.argv[6]) / 2))
    blurred = []
    for i in range(w * h):
        z = depth[i * 3]
        coc = coc_inf if z >= 1e29 or z <= 0 else coc_inf * abs(1 - focus / z)
        blurred.append(1 if coc >= 1.0 else 0)
    near_blur = dilate(blurred, w, h, radius)
    in_focus = [i for i in range(w * h) if not near_blur[i]]
    print(f"in focus: {len(in_focus)} px, psnr={psnr(ref, img, in_focus):.2f} dB")


main()
