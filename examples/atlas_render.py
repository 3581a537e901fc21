#!/usr/bin/python3
"""Draws a line of text from an atlas (atlas.png + msdf-atlas-gen atlas.json) alone, the way
an engine's shader does: one quad per glyph from planeBounds (em) and atlasBounds (atlas
pixels), advances and kerning pairs (em) moving the pen, bilinear samples of the atlas, the
distance reconstructed as atlas.type says (sdf and psdf: the one channel; msdf: the median of
R, G and B; mtsdf: the median of R, G and B, its alpha being the true SDF for effects), and
noc's alpha test: the sample's distance in screen pixels, d = (v - 0.5) * distanceRange *
(screen pixels per atlas pixel), gives the opacity clamp(d + 0.5, 0, 1). White text on black,
composited glyph over glyph. NumPy and Pillow only.

    atlas_render.py atlas.json "Text" out.png [--size PX] [--origin X,Y] [--canvas W,H]

--size is the em size on screen (default: the atlas's size); --origin is where the baseline
starts, in pixels from the image's top-left corner (y down); --canvas the image size. Without
them the image is sized to the text with 16 pixels of padding. Pages (atlas-1.png, ...) are
found beside the JSON's -o image by the name `noc atlas` gives them.
"""
import argparse
import json
import os
import sys

import numpy as np
from PIL import Image


def load_pages(json_path, info, image_path):
    pages = int(info["atlas"].get("pages", 1))
    stem, ext = os.path.splitext(image_path)
    out = []
    for p in range(pages):
        path = image_path if p == 0 else "%s-%d%s" % (stem, p, ext)
        out.append(read_image(path))
    return out


def read_image(path):
    """Pixels as floats 0..1, rows top first, channels last (h, w, c)."""
    img = Image.open(path)
    a = np.asarray(img).astype(np.float64)
    # Pillow opens a 16-bit grey PNG as mode I;16 (16-bit RGB(A) as 8-bit RGB(A)).
    depth = 65535.0 if img.mode.startswith("I") else 255.0
    if a.ndim == 2:
        a = a[..., None]
    return a / depth


def reconstruct(sample, kind):
    """The distance value (0.5 on the edge) from filtered texels (..., channels)."""
    if kind in ("msdf", "mtsdf"):
        r, g, b = sample[..., 0], sample[..., 1], sample[..., 2]
        return np.maximum(np.minimum(r, g), np.minimum(np.maximum(r, g), b))
    return sample[..., 0]


def bilinear(page, x, y):
    """Samples page (rows top first) at (x, y) in pixel units with pixel i's centre at
    i + 0.5, clamped to the edge: what a GPU's linear filter does."""
    h, w = page.shape[:2]
    fx, fy = x - 0.5, y - 0.5
    x0, y0 = np.floor(fx), np.floor(fy)
    tx, ty = fx - x0, fy - y0
    x0, y0 = x0.astype(int), y0.astype(int)
    xa, xb = np.clip(x0, 0, w - 1), np.clip(x0 + 1, 0, w - 1)
    ya, yb = np.clip(y0, 0, h - 1), np.clip(y0 + 1, 0, h - 1)
    tx, ty = tx[..., None], ty[..., None]
    top = page[ya, xa] * (1 - tx) + page[ya, xb] * tx
    bottom = page[yb, xa] * (1 - tx) + page[yb, xb] * tx
    return top * (1 - ty) + bottom * ty


def layout(info, text, size):
    """Quads (screen pixels about the pen's start, y down) and atlas bounds of each glyph."""
    by_cp = {g["unicode"]: g for g in info["glyphs"] if "unicode" in g}
    kern = {(k["unicode1"], k["unicode2"]): k["advance"] for k in info.get("kerning", [])}
    y_down = info["atlas"]["yOrigin"] == "top"
    pen, prev, quads = 0.0, None, []
    for ch in text:
        cp = ord(ch)
        g = by_cp.get(cp)
        if g is None:
            sys.exit("atlas_render: the atlas has no glyph for U+%04X" % cp)
        if prev is not None:
            pen += kern.get((prev, cp), 0.0) * size
        if "planeBounds" in g:
            pb, ab = g["planeBounds"], g["atlasBounds"]
            # Plane y is up from the baseline (yOrigin bottom) or down (top): screen y is down.
            top = pb["top"] if y_down else -pb["top"]
            bottom = pb["bottom"] if y_down else -pb["bottom"]
            quads.append((pen + pb["left"] * size, top * size, pen + pb["right"] * size,
                          bottom * size, ab, g.get("page", 0)))
        pen += g["advance"] * size
        prev = cp
    return quads


def render(info, pages, text, size, origin, canvas):
    atlas = info["atlas"]
    y_down = atlas["yOrigin"] == "top"
    scale = size / atlas["size"]  # screen pixels per atlas pixel
    frame = np.zeros((canvas[1], canvas[0]))
    for ql, qt, qr, qb, ab, page_index in layout(info, text, size):
        page = pages[page_index]
        ph = page.shape[0]
        x0, x1 = ql + origin[0], qr + origin[0]
        y0, y1 = qt + origin[1], qb + origin[1]
        # The pixels whose centres the quad covers, as a rasteriser fills a triangle pair.
        cx0, cx1 = int(np.ceil(x0 - 0.5)), int(np.floor(x1 - 0.5))
        cy0, cy1 = int(np.ceil(y0 - 0.5)), int(np.floor(y1 - 0.5))
        cx0, cy0 = max(cx0, 0), max(cy0, 0)
        cx1, cy1 = min(cx1, canvas[0] - 1), min(cy1, canvas[1] - 1)
        if cx1 < cx0 or cy1 < cy0:
            continue
        px = np.arange(cx0, cx1 + 1) + 0.5
        py = np.arange(cy0, cy1 + 1) + 0.5
        u = (px - x0) / (x1 - x0)  # 0..1 across the quad, left to right
        v = (py - y0) / (y1 - y0)  # 0..1 down the quad
        ax = ab["left"] + u * (ab["right"] - ab["left"])
        # Atlas rows counted from the page's top.
        if y_down:
            ay = ab["top"] + v * (ab["bottom"] - ab["top"])
        else:
            ay = ph - (ab["top"] + v * (ab["bottom"] - ab["top"]))
        gx, gy = np.meshgrid(ax, ay)
        sdf = reconstruct(bilinear(page, gx, gy), atlas["type"])
        alpha = np.clip((sdf - 0.5) * atlas["distanceRange"] * scale + 0.5, 0.0, 1.0)
        region = frame[cy0:cy1 + 1, cx0:cx1 + 1]
        region[:] = alpha + (1 - alpha) * region
    return frame


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("json")
    ap.add_argument("text")
    ap.add_argument("out")
    ap.add_argument("--image", help="page 0 of the atlas (default: the JSON's name, .png)")
    ap.add_argument("--size", type=float)
    ap.add_argument("--origin")
    ap.add_argument("--canvas")
    a = ap.parse_args()
    with open(a.json) as f:
        info = json.load(f)
    image = a.image or os.path.splitext(a.json)[0] + ".png"
    pages = load_pages(a.json, info, image)
    size = a.size or info["atlas"]["size"]
    if a.origin and a.canvas:
        origin = [float(v) for v in a.origin.split(",")]
        canvas = [int(v) for v in a.canvas.split(",")]
    else:
        quads = layout(info, a.text, size)
        if not quads:
            sys.exit("atlas_render: the text has no visible glyph")
        left = min(q[0] for q in quads)
        top = min(q[1] for q in quads)
        right = max(q[2] for q in quads)
        bottom = max(q[3] for q in quads)
        origin = [16 - left, 16 - top]
        canvas = [int(np.ceil(right - left)) + 32, int(np.ceil(bottom - top)) + 32]
    frame = render(info, pages, a.text, size, origin, canvas)
    Image.fromarray(np.round(frame * 255).astype(np.uint8), "L").save(a.out)


if __name__ == "__main__":
    main()
