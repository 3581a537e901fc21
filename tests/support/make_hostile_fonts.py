#!/usr/bin/python3
"""Writes the crafted fonts of the hardening tests (fontTools, Debian's python3-fonttools):

  polygons.ttf  'A', 'B', 'C': one self-intersecting polygon of 301, 1001 and 5001 points each
                (seeded random points on a circle, in random order: crossings grow as n^2);
                'a' a plain square; ' ' a space.
  twin.ttf      the same glyph indices and units per em as polygons.ttf, other advances.

usage: make_hostile_fonts.py OUT_DIR
"""
import math
import os
import random
import sys

from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen


def polygon(points, seed):
    rng = random.Random(seed)
    pts = []
    for _ in range(points):
        a = rng.random() * 2 * math.pi
        r = 300 + 150 * rng.random()
        pts.append((int(500 + r * math.cos(a)), int(400 + r * math.sin(a))))
    pen = TTGlyphPen(None)
    pen.moveTo(pts[0])
    for p in pts[1:]:
        pen.lineTo(p)
    pen.closePath()
    return pen.glyph()


def square():
    pen = TTGlyphPen(None)
    pen.moveTo((100, 0))
    pen.lineTo((100, 500))
    pen.lineTo((500, 500))
    pen.lineTo((500, 0))
    pen.closePath()
    return pen.glyph()


def build(path, family, advance):
    order = [".notdef", "space", "A", "B", "C", "a"]
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({0x20: "space", 0x41: "A", 0x42: "B", 0x43: "C", 0x61: "a"})
    empty = TTGlyphPen(None).glyph()
    fb.setupGlyf({".notdef": empty, "space": empty, "A": polygon(301, 1), "B": polygon(1001, 2),
                  "C": polygon(5001, 3), "a": square()})
    fb.setupHorizontalMetrics({g: (advance, 0) for g in order})
    fb.setupHorizontalHeader(ascent=900, descent=-100)
    fb.setupNameTable({"familyName": family, "styleName": "Regular"})
    fb.setupOS2()
    fb.setupPost()
    fb.save(path)


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    build(os.path.join(out, "polygons.ttf"), "Noc Polygons", 600)
    build(os.path.join(out, "twin.ttf"), "Noc Twin", 650)


if __name__ == "__main__":
    main()
