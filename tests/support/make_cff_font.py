#!/usr/bin/python3
"""Writes fractional-cff.otf, the CFF-flavoured OpenType font of tests/font/test_cff_coordinates.cpp
(fontTools, Debian's python3-fonttools). The committed file is this script's output; the test
needs no Python.

CFF charstrings hold coordinates as 16.16 fixed-point numbers, so a CFF glyph may sit at
109.386 font units. This font's glyphs do, on purpose (units per em 1000):

  'a'    one contour of lines and cubics at fractional coordinates, positive and negative;
         two of them (480.015625, 300.0078125) are exact multiples of 1/64 and 1/128.
  'b'    a triangle reaching x = 30000.3 (CFF's 16.16 stops at 32767), to see how much of a
         large coordinate's fraction survives (HarfBuzz draws in float: 1/512 unit there).
  'c'    degenerate segments: a zero-length line (FreeType's CFF engine drops it), a
         zero-length cubic (kept), and an end point within a unit of the start, so that the
         implied closing line is shorter than a unit (whole units make it vanish).
  space  no outline.

Advances: 'a' 600, 'b' 700, 'c' 500, space 250. Each coordinate is first rounded to 1/65536,
what a charstring can hold, so that the sum of its deltas is the coordinate exactly; the test
lists the same numbers (keep them in step).

usage: make_cff_font.py OUT_DIR
"""
import os
import sys

from fontTools.fontBuilder import FontBuilder
from fontTools.misc.psCharStrings import T2CharString
from fontTools.pens.t2CharStringPen import T2CharStringPen

UNITS_PER_EM = 1000


def fixed(v):
    return round(v * 65536) / 65536


# Contours as (command, points): "M" move, "L" line, "C" cubic (two controls and an end).
GLYPH_A = [
    ("M", [(109.386, 0.25)]),
    ("L", [(480.015625, -10.5)]),
    ("C", [(520.7, 200.123), (530.333, 400.9), (300.0078125, 610.47)]),
    ("L", [(95.111, 590.999)]),
    ("C", [(60.25, 400.4), (80.875, 200.6), (109.386, 0.25)]),
]
GLYPH_B = [
    ("M", [(-1200.6667, -800.125)]),
    ("L", [(30000.3, -800.125)]),
    ("L", [(30000.3, 25000.777)]),
]
GLYPH_C = [
    ("M", [(200.5, 100.25)]),
    ("L", [(400.75, 100.25)]),
    ("L", [(400.75, 100.25)]),
    ("C", [(400.75, 100.25), (400.75, 100.25), (400.75, 100.25)]),
    ("L", [(400.75, 300.5)]),
    ("L", [(200.9, 100.75)]),
]
ADVANCES = {".notdef": 500, "a": 600, "b": 700, "c": 500, "space": 250}


def charstring(width, contour):
    # roundTolerance=0 keeps the fractions (the default rounds every coordinate to an integer).
    pen = T2CharStringPen(width, None, roundTolerance=0)
    for command, points in contour:
        points = [(fixed(x), fixed(y)) for x, y in points]
        if command == "M":
            pen.moveTo(points[0])
        elif command == "L":
            pen.lineTo(points[0])
        else:
            pen.curveTo(*points)
    if contour:
        pen.closePath()
    return pen.getCharString()


def literal_charstring(width, contour):
    # One rmoveto, rlineto or rrcurveto per command, as written: the pen above would merge
    # them and leave out the zero-length segments that 'c' is about.
    program = [width]
    cur = (0.0, 0.0)
    for command, points in contour:
        points = [(fixed(x), fixed(y)) for x, y in points]
        for x, y in points:
            program += [x - cur[0], y - cur[1]]
            cur = (x, y)
        program.append({"M": "rmoveto", "L": "rlineto", "C": "rrcurveto"}[command])
    program.append("endchar")
    return T2CharString(program=program)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out_dir = sys.argv[1]
    order = [".notdef", "a", "b", "c", "space"]
    fb = FontBuilder(UNITS_PER_EM, isTTF=False)
    fb.setupGlyphOrder(order)
    fb.setupCharacterMap({ord("a"): "a", ord("b"): "b", ord("c"): "c", ord(" "): "space"})
    outlines = {".notdef": [], "a": GLYPH_A, "b": GLYPH_B, "c": GLYPH_C, "space": []}
    charstrings = {name: charstring(ADVANCES[name], outlines[name]) for name in order}
    charstrings["c"] = literal_charstring(ADVANCES["c"], GLYPH_C)
    fb.setupCFF("FractionalCFF-Regular", {"FullName": "Fractional CFF"}, charstrings, {})
    # Left side bearings: the x minimum of each outline, rounded down as hmtx holds integers.
    lsb = {".notdef": 0, "a": 60, "b": -1201, "c": 200, "space": 0}
    fb.setupHorizontalMetrics({name: (ADVANCES[name], lsb[name]) for name in order})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": "Fractional CFF", "styleName": "Regular"})
    fb.setupOS2(sTypoAscender=800, sTypoDescender=-200, usWinAscent=800, usWinDescent=200)
    fb.setupPost()
    fb.save(os.path.join(out_dir, "fractional-cff.otf"))


if __name__ == "__main__":
    main()
