#!/usr/bin/env python3
"""The Python module against the library's own outputs: a pack baked from Python (with few
iterations) and saved; noc.infer compared with the PNGs `noc infer` writes for that pack and
noc.exact_sdf with those of `noc sdf`; text rendered; errors raised as noc.Error with the
library's message; the GIL released during a bake.

Environment (set by ctest): PYTHONPATH (the module), NOC_EXE (the noc command), NOC_FONT_DIR,
NOC_TEST_OUT (a scratch folder)."""
import json
import os
import shutil
import subprocess
import threading
import time
import unittest

import numpy as np
from PIL import Image

import noc

FONT = os.path.join(os.environ["NOC_FONT_DIR"], "Arimo-Regular.ttf")
OUT = os.environ["NOC_TEST_OUT"]
NOC = os.environ["NOC_EXE"]
QUICK = dict(iterations=20, batch=256, near_samples=2048, band_samples=1024, seed=3)


def png16(path):
    """A 16-bit grayscale PNG as integers."""
    with Image.open(path) as im:
        return np.array(im, dtype=np.int64)


def quantised16(texture):
    """What write_png stores for a float texture: round-half-away of clamp(v, 0, 1) * 65535
    (the product in float32, as the library computes it)."""
    c = np.clip(np.nan_to_num(texture, nan=0.0), 0, 1).astype(np.float32)
    return np.floor((c * np.float32(65535)).astype(np.float64) + 0.5).astype(np.int64)


class NocModule(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(OUT, ignore_errors=True)
        os.makedirs(OUT)
        # The bake runs in a thread while this one counts: with the GIL released it counts on.
        result, ticks = {}, 0
        worker = threading.Thread(target=lambda: result.update(pack=noc.bake(FONT, "ab", **QUICK)))
        start = time.monotonic()
        worker.start()
        while worker.is_alive():
            ticks += 1
            time.sleep(0.001)
        worker.join()
        cls.bake_seconds = time.monotonic() - start
        cls.ticks = ticks
        cls.pack = result["pack"]
        cls.path = os.path.join(OUT, "ab.nocpack")
        cls.pack.save(cls.path)

    def test_version(self):
        self.assertRegex(noc.__version__, r"^\d+\.\d+\.\d+$")

    def test_bake_releases_the_gil(self):
        # ~1 ms a tick: a bake holding the GIL would let this thread tick once or twice at most.
        self.assertGreater(self.ticks, min(20, self.bake_seconds * 200))

    def test_pack_contents(self):
        p = noc.read_pack(self.path)
        self.assertEqual(p.glyph_count, 2)
        self.assertEqual(len(p), 2)
        self.assertEqual(p.chars, "ab")
        self.assertEqual([g["char"] for g in p.glyphs], ["a", "b"])
        self.assertEqual(p.codepoints.dtype, np.uint32)
        self.assertEqual(list(p.codepoints), [ord("a"), ord("b")])
        self.assertEqual(p.texture_size, 64)
        self.assertEqual(p.font_name, "Arimo-Regular")
        self.assertTrue(p.embeds_font)
        self.assertEqual(p.config["levels"], 4)
        self.assertEqual(p.config["hidden"], 64)
        self.assertEqual(p.params.dtype, np.float32)
        # The cache buffer layout: at least every glyph's parameters (it aligns its blocks).
        self.assertGreaterEqual(p.params.size, 2 * p.config["parameters_per_glyph"])
        np.testing.assert_array_equal(p.params, self.pack.params)
        self.assertEqual(p.masks.shape, (2, 64, 64))
        self.assertEqual(p.masks.dtype, np.uint8)
        self.assertTrue(set(np.unique(p.masks)) <= {0, 1, 2})
        np.testing.assert_array_equal(p.masks, self.pack.masks)

    def test_bake_keywords_reach_the_pack(self):
        # The pack records the settings it was trained with: noc info --json reads them back.
        info = json.loads(subprocess.run([NOC, "info", self.path, "--json"], check=True,
                                         capture_output=True, text=True).stdout)
        for key in ("iterations", "batch", "near_samples", "band_samples", "seed"):
            self.assertEqual(info["training"][key], QUICK[key], key)
        # The Pack's properties and glyph table against the same JSON (noc's own writer).
        p = noc.read_pack(self.path)
        self.assertEqual(p.spread, info["spread"])
        self.assertEqual(p.units_per_em, info["font"]["units_per_em"])
        self.assertEqual(p.texture_size, info["texture_size"])
        self.assertEqual(len(p.glyphs), len(info["glyphs"]))
        for mine, theirs in zip(p.glyphs, info["glyphs"]):
            self.assertEqual(mine["codepoint"], theirs["codepoint"])
            self.assertEqual(mine["glyph_index"], theirs["glyph_index"])
            self.assertAlmostEqual(mine["advance"], theirs["advance"], places=5)
            for got, want in [((mine["bearing_x"], mine["bearing_y"]), theirs["bearing"]),
                              ((mine["width"], mine["height"]), theirs["size"]),
                              (mine["fit"], [theirs["fit_scale"]] + theirs["fit_offset"])]:
                np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-6)

    def test_render_keywords_match_noc_render(self):
        # padding and background reach the frame: the image is noc render's, pixel for pixel.
        png = os.path.join(OUT, "render-kw.png")
        subprocess.run([NOC, "render", self.path, "--text", "ab", "--size", "27", "--padding",
                        "5", "--color", "#FF8020", "--background", "#204060", "-o", png],
                       check=True, capture_output=True)
        with Image.open(png) as im:
            cli = np.asarray(im.convert("RGBA"))
        mine = noc.render(self.pack, "ab", 27, color=(1, 128 / 255, 32 / 255, 1),
                          background=(32 / 255, 64 / 255, 96 / 255, 1), padding=5)
        np.testing.assert_array_equal(mine, cli)
        r = noc.Renderer(self.pack)
        np.testing.assert_array_equal(r.render("ab", 27, color=(1, 128 / 255, 32 / 255, 1),
                                               background=(32 / 255, 64 / 255, 96 / 255, 1),
                                               padding=5), cli)

    def check_against_noc_infer(self, size):
        args = [NOC, "infer", self.path, "--out", os.path.join(OUT, f"infer{size}")]
        if size:
            args += ["--size", str(size)]
        subprocess.run(args, check=True, capture_output=True)
        t = noc.infer(noc.read_pack(self.path), size)
        s = size or 64
        self.assertEqual(t.shape, (2, s, s))
        self.assertEqual(t.dtype, np.float32)
        for i, name in enumerate(["U+0061", "U+0062"]):
            written = png16(os.path.join(OUT, f"infer{size}", "ab", name + ".png"))
            # The same inference: every 16-bit texel equal to the float one quantised.
            np.testing.assert_array_equal(quantised16(t[i]), written)

    def test_infer_matches_noc_infer(self):
        self.check_against_noc_infer(0)

    def test_infer_at_another_size_matches_noc_infer(self):
        self.check_against_noc_infer(40)

    def test_exact_sdf_matches_noc_sdf(self):
        t = noc.exact_sdf(FONT, "ab", 32)
        self.assertEqual(t.shape, (2, 32, 32))
        subprocess.run([NOC, "sdf", FONT, "--chars", "ab", "--size", "32", "--out",
                        os.path.join(OUT, "sdf")], check=True, capture_output=True)
        for i, name in enumerate(["U+0061", "U+0062"]):
            written = png16(os.path.join(OUT, "sdf", "Arimo-Regular", name + ".png"))
            np.testing.assert_array_equal(quantised16(t[i]), written)
        # The model is near the exact SDF, even after 20 iterations, where it is sure.
        inferred = noc.infer(self.pack, 32)
        self.assertLess(float(np.median(np.abs(inferred - t))), 0.2)

    def test_render(self):
        image = noc.render(self.pack, "abba", 32)
        self.assertEqual(image.dtype, np.uint8)
        self.assertEqual(image.ndim, 3)
        self.assertEqual(image.shape[2], 4)
        self.assertGreater(image.shape[1], image.shape[0])
        self.assertEqual(list(image[0, 0]), [0, 0, 0, 255])  # the padding: opaque black
        self.assertGreater(int((image[..., 0] > 250).sum()), 20)  # white ink
        r = noc.Renderer(self.pack)
        np.testing.assert_array_equal(r.render("abba", 32), image)
        red = r.render("ab", 32, color=(1, 0, 0, 1))
        self.assertEqual(int(red[..., 1].max()), 0)
        self.assertGreater(int(red[..., 0].max()), 250)
        # A style graph: a green glow under the red fill reaches past the plain ink.
        style = os.path.join(OUT, "glow.json")
        with open(style, "w") as f:
            f.write('{"layers": [{"nodes": [{"type": "solid", "color": "#00FF00"},'
                    ' {"type": "outer_glow", "radius": "3px"}]}, {"nodes": [{"type": "fill"}]}]}')
        glowing = r.render("ab", 32, color=(1, 0, 0, 1), style=style)
        self.assertEqual(glowing.shape, red.shape)
        self.assertGreater(int((glowing[..., 1] > 60).sum()), 20)  # green where red had none
        self.assertGreater(int((glowing[..., 0] > 250).sum()), 10)
        np.testing.assert_array_equal(noc.render(self.pack, "ab", 32, color=(1, 0, 0, 1),
                                                 style=style), glowing)
        with open(style, "w") as f:
            f.write('{"layers": [{"nodes": [{"type": "sparkle"}]}]}')
        with self.assertRaises(noc.Error) as e:
            r.render("ab", 32, style=style)
        self.assertIn("glow.json: layer 1, node 1: unknown node type 'sparkle'", str(e.exception))

    def test_errors(self):
        with self.assertRaises(noc.Error) as e:
            noc.bake("no-such-font.ttf", "a", **QUICK)
        self.assertIn("no-such-font.ttf", str(e.exception))
        self.assertEqual(e.exception.kind, "file not found")
        self.assertIsInstance(e.exception, RuntimeError)
        with self.assertRaises(noc.Error) as e:
            noc.bake(FONT, "a\u3041", **QUICK)
        self.assertIn("U+3041", str(e.exception))
        self.assertEqual(e.exception.kind, "missing glyph")
        with self.assertRaises(noc.Error) as e:
            noc.infer(self.pack, 100000)
        self.assertIn("2048", str(e.exception))
        with self.assertRaises(noc.Error) as e:
            noc.read_pack(FONT)
        self.assertIn(FONT, str(e.exception))
        with self.assertRaises(noc.Error) as e:
            noc.render(self.pack, "z", 32)
        self.assertEqual(e.exception.kind, "missing glyph")
        with self.assertRaises(noc.Error):
            noc.bake(FONT, "a", iterations=-1)
        with self.assertRaises(noc.Error):
            noc.exact_sdf(FONT, "a", 5000)
        with self.assertRaises(noc.Error) as e:
            noc.render(self.pack, "a", 32, color=(2, 0, 0, 1))
        self.assertIn("colour", str(e.exception))
        with self.assertRaises(TypeError):
            noc.infer(None)

    def test_render_without_embedded_font(self):
        bare = noc.bake(FONT, "a", **dict(QUICK, iterations=0), embed_font=False)
        self.assertFalse(bare.embeds_font)
        with self.assertRaises(noc.Error) as e:
            noc.render(bare, "a", 16)
        self.assertIn("baked without its font", str(e.exception))
        self.assertEqual(noc.render(bare, "aa", 16, font=FONT).ndim, 3)

    def test_paths_with_nul_are_refused(self):
        # The C++ side would cut the path at the NUL: Pack.save("evil.png\0.nocpack") wrote
        # evil.png.
        evil = os.path.join(OUT, "evil.png")
        with self.assertRaises(ValueError):
            self.pack.save(evil + "\0.nocpack")
        self.assertFalse(os.path.exists(evil))
        with self.assertRaises(ValueError):
            noc.read_pack(self.path + "\0.x")
        with self.assertRaises(ValueError):
            noc.bake(FONT + "\0.x", "a", **QUICK)


if __name__ == "__main__":
    unittest.main(verbosity=2)
