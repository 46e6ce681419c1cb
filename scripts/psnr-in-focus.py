#!/usr/bin/env python3
"""PSNR (sRGB) of IMAGE against REFERENCE over the pixels in focus: those whose CoC is under
1 px with no pixel of CoC >= 1 px within half the largest CoC (a square window), from the
planar depth DEPTH (all three .pfm, linear). The CoC is the thin lens' A·f/Zf·W/S·|1 − Zf/z|,
given by its value at infinity (dofgraph lens prints it) and the focus distance.

  scripts/psnr-in-focus.py DEPTH.pfm REFERENCE.pfm IMAGE.pfm FOCUS_M COC_AT_INFINITY_PX LARGEST_COC_PX

DEPTH: a graph whose output is depth.linear_depth; REFERENCE: the anti-aliased pinhole
(graphs/accumulation.json at camera.f_number=1e6); docs/benchmark.md has the commands."""
import math
import struct
import sys


def read_pfm(path):
    with open(path, "rb") as f:
        f.readline()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        return w, h, struct.unpack(("<" if scale < 0 else ">") + "%df" % (w * h * 3), f.read())


def srgb(v):
    v = min(max(v, 0.0), 1.0)
    return v * 12.92 if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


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
    se, n = 0.0, 0
    for i in range(w * h):
        if near_blur[i]:
            continue
        se += sum((srgb(img[i * 3 + c]) - srgb(ref[i * 3 + c])) ** 2 for c in range(3))
        n += 1
    psnr = 10 * math.log10(3 * n / se) if se > 0 else float("inf")
    print(f"in focus: {n} px, psnr={psnr:.2f} dB")


main()
