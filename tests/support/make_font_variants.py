#!/usr/bin/python3
"""Writes variants of one font for the tests of packs that must not be mixed
(tests/cli/cli_shards.cmake):

  collection FONT OUT.ttc   a font collection of two copies of FONT (fontTools, Debian's
                            python3-fonttools): faces that differ in nothing but their index
  rebuilt FONT OUT          FONT with one bit of its 'head' table's checkSumAdjustment flipped:
                            the same size, name and outlines (FreeType does not check the sum),
                            another SHA-256

usage: make_font_variants.py collection|rebuilt FONT OUT
"""
import sys


def collection(font, out):
    from fontTools.ttLib import TTCollection, TTFont

    c = TTCollection()
    c.fonts = [TTFont(font), TTFont(font)]
    c.save(out)


def rebuilt(font, out):
    b = bytearray(open(font, "rb").read())
    tables = int.from_bytes(b[4:6], "big")
    for i in range(tables):
        record = 12 + 16 * i
        if b[record:record + 4] == b"head":
            offset = int.from_bytes(b[record + 8:record + 12], "big")
            b[offset + 8] ^= 1  # checkSumAdjustment: version 4, fontRevision 4, then this
            open(out, "wb").write(b)
            return
    sys.exit(f"{font}: no 'head' table")


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("collection", "rebuilt"):
        sys.exit(__doc__)
    {"collection": collection, "rebuilt": rebuilt}[sys.argv[1]](sys.argv[2], sys.argv[3])


if __name__ == "__main__":
    main()
