#!/usr/bin/env python3
"""The Python package in a few lines: bake five glyphs (with a progress callable), save and read
the pack, infer its textures, render a word, write an SDF atlas (for examples/atlas_render.py)
and list the OpenCL devices. Run by the test python.venv_install from a virtual environment
the package was pip-installed into:
    python3 examples/python_bindings.py FONT OUT_DIR [ITERATIONS]"""
import os
import sys

import noc
from PIL import Image

font, out = sys.argv[1], sys.argv[2]
iterations = int(sys.argv[3]) if len(sys.argv) > 3 else 300  # a quick bake; the paper trains 3000


def progress(p):  # a noc.BakeProgress; returning True would cancel the bake (noc.Cancelled)
    if p.step == p.steps:
        print("baked %d glyphs in %.1f s, loss %.4f" % (p.glyphs, p.elapsed_seconds, p.loss))


pack = noc.bake(font, "Neuro", iterations=iterations, progress=progress)
pack.save(os.path.join(out, "neuro.nocpack"))
pack = noc.read_pack(os.path.join(out, "neuro.nocpack"))
print(pack, pack.chars, pack.config["levels"], "levels")

textures = noc.infer(pack, 64)  # float32 (glyphs, 64, 64): the normalised SDF, 0.5 on the outline
print("inferred", textures.shape, "inside texels:", int((textures > 0.5).sum()))

image = noc.render(pack, "Neuro", 96)  # uint8 (height, width, 4), straight RGBA
Image.fromarray(image).save(os.path.join(out, "neuro.png"))
print("rendered", image.shape[1], "x", image.shape[0])

atlas = noc.atlas(pack, size=32)  # the pages as float32 arrays: atlas.pages
atlas.save(os.path.join(out, "neuro-atlas.png"), json=os.path.join(out, "neuro-atlas.json"))
print(atlas, "page 0:", atlas.pages[0].shape)

print("devices:", ", ".join(d["name"] + (" (default)" if d["default"] else "")
                            for d in noc.devices()))
