#!/usr/bin/env python3
"""The Python module in a few lines: bake two glyphs, save and read the pack, infer its
textures, render a word. Run by the test python.example.
    PYTHONPATH=<prefix>/lib/python3.11/site-packages examples/python_bindings.py FONT OUT_DIR"""
import os
import sys

import noc
from PIL import Image

font, out = sys.argv[1], sys.argv[2]
iterations = int(sys.argv[3]) if len(sys.argv) > 3 else 300  # a quick bake; the paper trains 3000

pack = noc.bake(font, "Neuro", iterations=iterations)
pack.save(os.path.join(out, "neuro.nocpack"))
pack = noc.read_pack(os.path.join(out, "neuro.nocpack"))
print(pack, pack.chars, pack.config["levels"], "levels")

textures = noc.infer(pack, 64)  # float32 (glyphs, 64, 64): the normalised SDF, 0.5 on the outline
print("inferred", textures.shape, "inside texels:", int((textures > 0.5).sum()))

image = noc.render(pack, "Neuro", 96)  # uint8 (height, width, 4), straight RGBA
Image.fromarray(image).save(os.path.join(out, "neuro.png"))
print("rendered", image.shape[1], "x", image.shape[0])
