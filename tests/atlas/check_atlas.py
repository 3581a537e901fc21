#!/usr/bin/python3
"""Checks of `noc atlas` output for tests/cli/cli_atlas.cmake (NumPy and Pillow only).

  check_atlas.py json ATLAS.json IMAGE SIZE PXRANGE YORIGIN [TYPE]
      msdf-atlas-gen's field names and units: planeBounds and advance in em, atlasBounds in
      pixels inside the page (y measured as yOrigin says), the quad's em extent times the size
      equal to its pixel extent, and the page's pixels: the SDF ramp where the boxes are (of
      the median for msdf and mtsdf, whose pages have 3 and 4 channels; TYPE default sdf), the
      space listed with an advance and no box.
  check_atlas.py flip BOTTOM.json TOP.json
      the same atlas with yOrigin bottom and top: every y mirrored, x unchanged.
  check_atlas.py fnt ATLAS.fnt ATLAS.json    BMFont text: required lines and fields, agreeing
  check_atlas.py bmjson BM.json ATLAS.json   BMFont JSON: required fields, distanceField
  check_atlas.py kern ATLAS.json A B         a negative kerning pair for code points A, B
  check_atlas.py rms A.png B.png MAX         per-pixel RMS (0..255, first channel) <= MAX
"""
import json
import sys

import numpy as np
from PIL import Image


def fail(msg):
    sys.exit("check_atlas: " + msg)


def need(obj, keys, where):
    for k in keys:
        if k not in obj:
            fail("%s lacks '%s'" % (where, k))


def load(path):
    with open(path) as f:
        return json.load(f)


def gray(path):
    img = Image.open(path)
    a = np.asarray(img).astype(np.float64)
    if a.ndim == 3:
        a = a[..., 0]
    return a / (65535.0 if img.mode.startswith("I") else 255.0)


def field(path, kind):
    """The page's distance values (0.5 on the edge) as the reader reconstructs them, after
    checking its channel count against the type."""
    img = Image.open(path)
    a = np.asarray(img).astype(np.float64) / (65535.0 if img.mode.startswith("I") else 255.0)
    channels = 1 if a.ndim == 2 else a.shape[2]
    want = {"sdf": 1, "psdf": 1, "msdf": 3, "mtsdf": 4}[kind]
    if channels != want:
        fail("a %s page has %d channels, not %d" % (kind, channels, want))
    if want == 1:
        return a
    r, g, b = a[..., 0], a[..., 1], a[..., 2]
    return np.maximum(np.minimum(r, g), np.minimum(np.maximum(r, g), b))


def check_json(path, image, size, pxrange, yorigin, kind="sdf"):
    d = load(path)
    need(d, ["atlas", "metrics", "glyphs", "kerning"], "the JSON")
    a = d["atlas"]
    need(a, ["type", "distanceRange", "distanceRangeMiddle", "size", "width", "height", "yOrigin"],
         "atlas")
    if a["type"] != kind or a["distanceRange"] != pxrange or a["size"] != size:
        fail("atlas type/range/size: %r" % a)
    if a["yOrigin"] != yorigin:
        fail("yOrigin %r, expected %r" % (a["yOrigin"], yorigin))
    m = d["metrics"]
    need(m, ["emSize", "lineHeight", "ascender", "descender", "underlineY", "underlineThickness"],
         "metrics")
    sign = 1 if yorigin == "bottom" else -1
    # In em: a Latin font's ascender is about 0.7..1.2 em above the baseline.
    if m["emSize"] != 1 or not 0.6 < sign * m["ascender"] < 1.3 or not -0.5 < sign * m["descender"] < 0:
        fail("metrics not in em with y %s: %r" % ("up" if sign > 0 else "down", m))
    if not 0.9 < m["lineHeight"] < 1.6 or not 0 < m["underlineThickness"] < 0.2:
        fail("metrics: %r" % m)
    page = field(image, kind)
    if page.shape != (a["height"], a["width"]):
        fail("page is %r, JSON says %dx%d" % (page.shape, a["width"], a["height"]))
    W, H = a["width"], a["height"]
    boxes = 0
    covered = np.zeros(page.shape, bool)
    for g in d["glyphs"]:
        if ("unicode" in g) == ("index" in g):
            fail("a glyph needs exactly one of unicode, index: %r" % g)
        need(g, ["advance"], "glyph")
        if not 0 <= g["advance"] < 3:
            fail("advance not in em: %r" % g)
        if "planeBounds" not in g:
            continue
        boxes += 1
        pb, ab = g["planeBounds"], g["atlasBounds"]
        for b in (pb, ab):
            need(b, ["left", "bottom", "right", "top"], "bounds")
        if not all(-1.5 < pb[k] < 2.5 for k in pb):
            fail("planeBounds not in em: %r" % pb)
        if not (0 <= ab["left"] < ab["right"] <= W):
            fail("atlasBounds x outside the page: %r" % ab)
        if not (0 <= min(ab["bottom"], ab["top"]) and max(ab["bottom"], ab["top"]) <= H):
            fail("atlasBounds y outside the page: %r" % ab)
        # y up (bottom origin): top above bottom in both; y down: top below in numbers.
        if (pb["top"] > pb["bottom"]) != (yorigin == "bottom"):
            fail("planeBounds y direction for yOrigin %s: %r" % (yorigin, pb))
        if (ab["top"] > ab["bottom"]) != (yorigin == "bottom"):
            fail("atlasBounds y direction for yOrigin %s: %r" % (yorigin, ab))
        if abs((pb["right"] - pb["left"]) * size - (ab["right"] - ab["left"])) > 1e-6 or \
           abs(abs(pb["top"] - pb["bottom"]) * size - abs(ab["top"] - ab["bottom"])) > 1e-6:
            fail("quad's em size x atlas size != its pixel size: %r %r" % (pb, ab))
        x0, x1 = int(ab["left"] - 0.5), int(ab["right"] + 0.5)
        if yorigin == "bottom":
            r0, r1 = int(H - ab["top"] - 0.5), int(H - ab["bottom"] + 0.5)
        else:
            r0, r1 = int(ab["top"] - 0.5), int(ab["bottom"] + 0.5)
        box = page[r0:r1, x0:x1]
        covered[r0:r1, x0:x1] = True
        # The box's rim lies outside the ink by half the range; its ink reaches past the edge.
        rim = np.concatenate([box[0], box[-1], box[:, 0], box[:, -1]])
        if rim.max() >= 0.5:
            fail("a box's edge pixels are not outside the glyph: max %g" % rim.max())
        if box.max() <= 0.5:
            fail("a box holds no inside: %r" % g)
    if boxes == 0:
        fail("no glyph boxes")
    space = [g for g in d["glyphs"] if g.get("unicode") == 32]
    if len(space) != 1 or "planeBounds" in space[0] or not space[0]["advance"] > 0:
        fail("the space is not listed once with an advance and no box: %r" % space)
    if page[~covered].max(initial=0) != 0:
        fail("pixels outside every box are not 0")
    for k in d["kerning"]:
        need(k, ["unicode1", "unicode2", "advance"], "kerning pair")
        if not -0.5 < k["advance"] < 0.5 or k["advance"] == 0:
            fail("kerning not in em: %r" % k)
    print("json ok: %d glyphs, %d boxes, %d kerning pairs, page %dx%d" %
          (len(d["glyphs"]), boxes, len(d["kerning"]), W, H))


def check_flip(bottom_path, top_path):
    b, t = load(bottom_path), load(top_path)
    H = b["atlas"]["height"]
    for k in ("ascender", "descender", "underlineY"):
        if abs(b["metrics"][k] + t["metrics"][k]) > 1e-9:
            fail("metrics.%s not mirrored" % k)
    for gb, gt in zip(b["glyphs"], t["glyphs"]):
        if "planeBounds" not in gb:
            continue
        pb, pt, ab, at = gb["planeBounds"], gt["planeBounds"], gb["atlasBounds"], gt["atlasBounds"]
        ok = all(abs(pb[k] - pt[k]) < 1e-9 and abs(ab[k] - at[k]) < 1e-9 for k in ("left", "right"))
        ok = ok and all(abs(pb[k] + pt[k]) < 1e-9 for k in ("top", "bottom"))
        ok = ok and all(abs(H - ab[k] - at[k]) < 1e-9 for k in ("top", "bottom"))
        if not ok:
            fail("yOrigin top is not the mirror of bottom: %r %r" % (gb, gt))
    print("flip ok")


def parse_fnt(path):
    lines = {}
    for raw in open(path):
        parts = raw.split()
        if not parts:
            continue
        fields = {}
        for p in parts[1:]:
            k, _, v = p.partition("=")
            fields[k] = v.strip('"')
        lines.setdefault(parts[0], []).append(fields)
    return lines


def check_fnt(path, json_path):
    d = load(json_path)
    L = parse_fnt(path)
    for kind in ("info", "common", "page", "chars", "char", "kernings"):
        if kind not in L:
            fail("%s: no '%s' line" % (path, kind))
    need(L["info"][0], ["face", "size", "padding", "spacing"], "info")
    need(L["common"][0], ["lineHeight", "base", "scaleW", "scaleH", "pages"], "common")
    need(L["page"][0], ["id", "file"], "page")
    c = L["common"][0]
    if int(c["scaleW"]) != d["atlas"]["width"] or int(c["scaleH"]) != d["atlas"]["height"]:
        fail("common scaleW/scaleH differ from the atlas")
    if int(L["chars"][0]["count"]) != len(L["char"]):
        fail("chars count")
    size = d["atlas"]["size"]
    by_cp = {g["unicode"]: g for g in d["glyphs"]}
    for ch in L["char"]:
        need(ch, ["id", "x", "y", "width", "height", "xoffset", "yoffset", "xadvance", "page",
                  "chnl"], "char")
        g = by_cp[int(ch["id"])]
        if abs(int(ch["xadvance"]) - g["advance"] * size) > 0.5 + 1e-9:
            fail("xadvance is not the advance in pixels: %r" % ch)
        if "planeBounds" in g:
            if int(ch["width"]) != round(g["atlasBounds"]["right"] - g["atlasBounds"]["left"] + 1):
                fail("char width is not the box's: %r" % ch)
            # xoffset: the box's left edge, half a pixel outside the quad.
            if abs(int(ch["xoffset"]) - (g["planeBounds"]["left"] * size - 0.5)) > 1e-6:
                fail("xoffset: %r" % ch)
            # The box's top edge lies base - yoffset pixels above the baseline.
            top = int(c["base"]) - int(ch["yoffset"])
            if abs(top - (g["planeBounds"]["top"] * size + 0.5)) > 1e-6:
                fail("yoffset: %r" % ch)
    if int(L["kernings"][0]["count"]) != len(L.get("kerning", [])):
        fail("kernings count")
    print("fnt ok: %d chars" % len(L["char"]))


def check_bmjson(path, json_path):
    d, a = load(path), load(json_path)
    need(d, ["pages", "chars", "info", "common", "distanceField", "kernings"], "BMFont JSON")
    need(d["distanceField"], ["fieldType", "distanceRange"], "distanceField")
    if d["distanceField"]["fieldType"] != a["atlas"]["type"] or \
       d["distanceField"]["distanceRange"] != a["atlas"]["distanceRange"]:
        fail("distanceField: %r" % d["distanceField"])
    need(d["common"], ["lineHeight", "base", "scaleW", "scaleH", "pages"], "common")
    need(d["info"], ["face", "size", "padding", "spacing"], "info")
    for ch in d["chars"]:
        need(ch, ["id", "char", "x", "y", "width", "height", "xoffset", "yoffset", "xadvance",
                  "page", "chnl"], "char")
        if ord(ch["char"]) != ch["id"]:
            fail("char and id differ: %r" % ch)
    for k in d["kernings"]:
        need(k, ["first", "second", "amount"], "kerning")
    print("bmfont json ok: %d chars" % len(d["chars"]))


def check_kern(path, a, b):
    d = load(path)
    for k in d["kerning"]:
        if k["unicode1"] == a and k["unicode2"] == b:
            if k["advance"] >= 0:
                fail("pair %d,%d does not kern tighter: %r" % (a, b, k))
            print("kern %d %d: %.17g em" % (a, b, k["advance"]))
            return
    fail("no kerning pair %d,%d" % (a, b))


def check_rms(a_path, b_path, limit):
    a, b = gray(a_path) * 255, gray(b_path) * 255
    if a.shape != b.shape:
        fail("images differ in size: %r %r" % (a.shape, b.shape))
    rms = float(np.sqrt(np.mean((a - b) ** 2)))
    print("rms %.4f / 255 (limit %g), max %.1f, ink %.0f vs %.0f" %
          (rms, limit, float(np.abs(a - b).max()), a.sum() / 255, b.sum() / 255))
    if b.max() < 200:
        fail("the reference image has no ink")
    if rms > limit:
        fail("per-pixel RMS %.4f exceeds %g" % (rms, limit))


def main():
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "json":
        check_json(args[0], args[1], float(args[2]), float(args[3]), args[4], *args[5:6])
    elif cmd == "flip":
        check_flip(args[0], args[1])
    elif cmd == "fnt":
        check_fnt(args[0], args[1])
    elif cmd == "bmjson":
        check_bmjson(args[0], args[1])
    elif cmd == "kern":
        check_kern(args[0], int(args[1]), int(args[2]))
    elif cmd == "rms":
        check_rms(args[0], args[1], float(args[2]))
    else:
        fail("unknown check " + cmd)


if __name__ == "__main__":
    main()
