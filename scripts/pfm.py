"""Linear .pfm images and PSNR on their sRGB encoding over a set of pixels: what the region
checks in scripts/ (psnr-in-focus.py, psnr-behind-bars.py) share. `dofgraph compare` does the
whole image."""
import math
import struct


def read_pfm(path):
    """Width, height and the rows of rgb floats, bottom row first (as the file holds them)."""
    with open(path, "rb") as f:
        f.readline()
        w, h = map(int, f.readline().split())
        scale = float(f.readline())
        return w, h, struct.unpack(("<" if scale < 0 else ">") + "%df" % (w * h * 3), f.read())


def srgb(v):
    v = min(max(v, 0.0), 1.0)
    return v * 12.92 if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055


def psnr(reference, image, pixels):
    """PSNR in dB over the pixel indices `pixels` (y · width + x), all three channels."""
    se, n = 0.0, 0
    for i in pixels:
        se += sum((srgb(image[i * 3 + c]) - srgb(reference[i * 3 + c])) ** 2 for c in range(3))
        n += 3
    return 10 * math.log10(n / se) if se > 0 else float("inf")
