#!/usr/bin/env python3
"""A render of several lines against renders of each line alone (noc render, the same style):
line k is the single render of its text shifted down by k line heights (LINE pixels), the
image is as much taller, and nothing else is drawn.

    check_lines.py LINE MULTI.png LINE0.png LINE1.png ...
"""
import sys

import numpy as np
from PIL import Image


def load(path):
    return np.asarray(Image.open(path).convert("RGBA")).astype(int)


def main():
    line = int(sys.argv[1])
    multi = load(sys.argv[2])
    singles = [load(p) for p in sys.argv[3:]]
    height = singles[0].shape[0]
    assert all(s.shape[0] == height for s in singles), "the lines' renders differ in height"
    want = (height + line * (len(singles) - 1), max(s.shape[1] for s in singles))
    assert multi.shape[:2] == want, f"{multi.shape[:2]} is not {want} (lines {line} px apart)"
    background = multi[0, 0]
    covered = np.zeros(multi.shape[:2], bool)
    for k, single in enumerate(singles):
        h, w = single.shape[:2]
        got = multi[k * line:k * line + h, :w]
        diff = int(np.abs(got - single).max())
        assert diff <= 1, f"line {k} differs from its own render by {diff}/255"
        covered[k * line:k * line + h, :w] = True
    stray = int(np.abs(multi[~covered] - background).max()) if (~covered).any() else 0
    assert stray == 0, f"pixels outside every line's frame differ from the background by {stray}"
    print(f"{len(singles)} lines, {line} px apart, {multi.shape[1]}x{multi.shape[0]}")


if __name__ == "__main__":
    main()
