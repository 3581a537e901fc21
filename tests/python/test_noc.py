#!/usr/bin/env python3
"""The Python module against the library's own outputs: a pack baked from Python (with few
iterations) and saved; noc.infer compared with the PNGs `noc infer` writes for that pack and
noc.exact_sdf with those of `noc sdf`; text rendered; errors raised as noc.Error with the
library's message; the GIL released during a bake; the bake's progress callable (reports,
cancelling, exceptions); noc.convert, noc.atlas, noc.edit and noc.refine against the files
`noc convert`, `noc atlas`, `noc edit` and `noc refine` write; Pack.from_arrays; noc.devices
against `noc devices`.

Environment (set by ctest): PYTHONPATH (the module), NOC_EXE (the noc command), NOC_FONT_DIR,
NOC_TEST_OUT (a scratch folder)."""
import json
import os
import re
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


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def run_noc(*args):
    return subprocess.run([NOC] + [str(a) for a in args], check=True, capture_output=True,
                          text=True).stdout


class Progress(unittest.TestCase):
    """noc.bake's progress callable."""

    ONE = dict(QUICK, iterations=12)

    def test_reports_the_bake(self):
        seen = []
        pack = noc.bake(FONT, "ab", **self.ONE, progress=seen.append)
        self.assertGreaterEqual(len(seen), 2)
        self.assertIsInstance(seen[0], noc.BakeProgress)
        self.assertEqual(seen[0].step, 0)  # the plan, before any work
        self.assertEqual(seen[0].estimated_seconds, 0)
        for p in seen:
            self.assertEqual((p.glyphs, p.steps, p.groups), (2, 12, 1))
            self.assertEqual((p.group, p.group_first, p.group_last), (0, 0, 2))
            self.assertGreaterEqual(p.elapsed_seconds, 0)
        self.assertEqual(seen[-1].step, 12)
        self.assertAlmostEqual(seen[-1].fraction, 1.0)
        self.assertEqual([p.fraction for p in seen], sorted(p.fraction for p in seen))
        self.assertGreater(seen[-1].loss, 0)
        # Reporting changes nothing: the models of a bake without a callable.
        np.testing.assert_array_equal(pack.params, noc.bake(FONT, "ab", **self.ONE).params)

    def test_true_cancels_and_leaves_the_output(self):
        path = os.path.join(OUT, "kept.nocpack")
        kept = noc.bake(FONT, "a", **dict(self.ONE, iterations=0))
        kept.save(path)
        before = read_bytes(path)
        seen = []

        def cancel(p):
            seen.append(p.step)
            return p.step > 0

        pack = kept
        with self.assertRaises(noc.Cancelled) as e:
            pack = noc.bake(FONT, "ab", **self.ONE, progress=cancel)
        self.assertIsInstance(e.exception, noc.Error)
        self.assertEqual(e.exception.kind, "cancelled")
        self.assertIn("cancelled by the progress callback at step", str(e.exception))
        self.assertEqual(seen[0], 0)
        self.assertLess(seen[-1], 12)  # stopped at its first report after a step
        self.assertIs(pack, kept)
        self.assertEqual(read_bytes(path), before)
        # A false or None return goes on.
        self.assertEqual(len(noc.bake(FONT, "a", **self.ONE, progress=lambda p: None)), 1)

    def test_bake_to_file_resumes_and_shards(self):
        out = os.path.join(OUT, "to_file.nocpack")
        whole = os.path.join(OUT, "to_file_whole.nocpack")
        for p in (out, out + ".partial"):
            if os.path.exists(p):
                os.remove(p)
        grouped = dict(self.ONE, group=1)  # two groups of one glyph
        with self.assertRaises(noc.Cancelled):
            noc.bake_to_file(FONT, out, "ab", **grouped,
                             progress=lambda p: p.group == 1 and p.step > 0)
        self.assertFalse(os.path.exists(out))
        self.assertTrue(os.path.exists(out + ".partial"))  # the first group's models
        first = []
        self.assertEqual(noc.bake_to_file(FONT, out, "ab", **grouped, resume=True,
                                          progress=lambda p: first.append(p.group_first)
                                          if p.step > 0 else None), 2)
        self.assertEqual(first[0], 1)  # glyph 0 came from the partial
        self.assertFalse(os.path.exists(out + ".partial"))
        noc.bake_to_file(FONT, whole, "ab", **grouped)
        self.assertEqual(read_bytes(out), read_bytes(whole))
        # What noc.bake makes of the same settings, saved.
        mem = os.path.join(OUT, "to_file_memory.nocpack")
        noc.bake(FONT, "ab", **grouped).save(mem)
        self.assertEqual(read_bytes(mem), read_bytes(whole))
        part = os.path.join(OUT, "to_file_part.nocpack")
        self.assertEqual(noc.bake_to_file(FONT, part, "ab", **grouped, shard="2/2",
                                          precision="fp16"), 1)
        self.assertEqual(list(noc.read_pack(part).codepoints), [ord("b")])
        self.assertEqual(noc.read_pack(part).storage, "fp16")
        with self.assertRaises(noc.Error):
            noc.bake_to_file(FONT, FONT, "a", **self.ONE)  # never over the font
        with self.assertRaises(noc.Error):
            noc.bake_to_file(FONT, part, "a", **self.ONE, shard="3/2")

    def test_an_exception_stops_the_bake_and_is_raised(self):
        class Stop(Exception):
            pass

        def boom(p):
            raise Stop("from the callable at %d" % p.step)

        with self.assertRaises(Stop) as e:
            noc.bake(FONT, "a", **self.ONE, progress=boom)
        self.assertEqual(str(e.exception), "from the callable at 0")
        with self.assertRaises(TypeError):
            noc.bake(FONT, "a", **self.ONE, progress=lambda: None)  # takes no argument

    def test_the_gil_is_free_between_reports(self):
        # The bake (in a thread) takes the GIL only for its reports: this thread counts on.
        calls, ticks = [], 0
        worker = threading.Thread(target=lambda: noc.bake(FONT, "ab", **self.ONE,
                                                          progress=calls.append))
        start = time.monotonic()
        worker.start()
        while worker.is_alive():
            ticks += 1
            time.sleep(0.001)
        worker.join()
        seconds = time.monotonic() - start
        self.assertGreaterEqual(len(calls), 2)
        self.assertGreater(ticks, min(20, seconds * 200))


class LibraryCalls(unittest.TestCase):
    """The bindings of convert, atlas, edit, refine, from_arrays and devices against the CLI."""

    @classmethod
    def setUpClass(cls):
        os.makedirs(OUT, exist_ok=True)
        cls.path = os.path.join(OUT, "lib-ab.nocpack")
        noc.bake(FONT, "ab", **QUICK).save(cls.path)
        cls.pack = noc.read_pack(cls.path)

    def test_convert_matches_noc_convert(self):
        for precision, compress, flags in [("fp16", True, ["--precision", "fp16", "--compress"]),
                                           (None, True, ["--compress"]),
                                           ("fp16", None, ["--precision", "fp16"])]:
            with self.subTest(flags=flags):
                cli = os.path.join(OUT, "convert-cli.nocpack")
                mine = os.path.join(OUT, "convert-py.nocpack")
                run_noc("convert", self.path, "-o", cli, *flags)
                converted = noc.convert(self.pack, precision, compress)
                converted.save(mine)
                self.assertEqual(read_bytes(mine), read_bytes(cli))
                # In memory, the parameters the file holds (fp16 rounds them).
                np.testing.assert_array_equal(converted.params, noc.read_pack(cli).params)
                self.assertEqual(converted.storage, noc.read_pack(cli).storage)
        self.assertEqual(self.pack.storage, "fp32")
        self.assertEqual(noc.convert(self.pack).storage, "fp32")
        with self.assertRaises(noc.Error):
            noc.convert(self.pack, "fp8")

    def check_atlas(self, source, py_source, extra):
        cli_dir, py_dir = os.path.join(OUT, "atlas-cli"), os.path.join(OUT, "atlas-py")
        for d in (cli_dir, py_dir):
            shutil.rmtree(d, ignore_errors=True)
            os.makedirs(d)
        names = ["atlas.png", "atlas.json", "atlas.fnt", "bm.json"]
        run_noc("atlas", source, "-o", os.path.join(cli_dir, "atlas.png"), "--json",
                os.path.join(cli_dir, "atlas.json"), "--fnt", os.path.join(cli_dir, "atlas.fnt"),
                "--bmfont-json", os.path.join(cli_dir, "bm.json"), "--size", "24",
                "--max-page", "64", *extra)
        kwargs = dict(size=24, max_page=64)
        for flag in ("--chars", "--type"):
            if flag in extra:
                kwargs[flag[2:]] = extra[extra.index(flag) + 1]
        a = noc.atlas(py_source, **kwargs)
        a.save(os.path.join(py_dir, "atlas.png"), json=os.path.join(py_dir, "atlas.json"),
               fnt=os.path.join(py_dir, "atlas.fnt"), bmfont_json=os.path.join(py_dir, "bm.json"))
        written = sorted(os.listdir(cli_dir))
        self.assertEqual(sorted(os.listdir(py_dir)), written)
        for name in written:
            self.assertEqual(read_bytes(os.path.join(py_dir, name)),
                             read_bytes(os.path.join(cli_dir, name)), name)
        self.assertEqual(a.json("atlas.png"), read_bytes(os.path.join(cli_dir, "atlas.json"))
                         .decode())
        self.assertEqual(a.fnt("atlas.png"), read_bytes(os.path.join(cli_dir, "atlas.fnt"))
                         .decode())
        # The pages as arrays: what the PNGs quantise.
        for i, page in enumerate(a.pages):
            name = "atlas.png" if i == 0 else "atlas-%d.png" % i
            with Image.open(os.path.join(cli_dir, name)) as im:
                png = np.asarray(im)
            self.assertEqual(page.dtype, np.float32)
            self.assertEqual(page.shape, png.shape)
            q = np.floor(np.clip(page, 0, 1).astype(np.float32) * np.float32(255) + 0.5)
            np.testing.assert_array_equal(q.astype(np.uint8), png)
        return a, written

    def test_atlas_of_a_pack_matches_noc_atlas(self):
        a, written = self.check_atlas(self.path, self.pack, [])
        self.assertEqual(a.glyph_count, 3)  # a, b and the space
        self.assertIn("atlas.png", written)

    def test_atlas_of_a_font_matches_noc_atlas(self):
        a, written = self.check_atlas(FONT, FONT, ["--chars", "A-Za-z"])
        self.assertGreater(len(a.pages), 1)  # 64-pixel pages: atlas-1.png and on
        self.assertIn("atlas-1.png", written)
        self.assertGreater(a.kerning_pairs, 0)
        with self.assertRaises(noc.Error) as e:
            noc.atlas(FONT, chars="a\u3041")
        self.assertEqual(e.exception.kind, "missing glyph")
        with self.assertRaises(noc.Error):
            a.save(os.path.join(OUT, "atlas.jpg"))

    def test_msdf_atlas_of_a_font_matches_noc_atlas(self):
        a, _ = self.check_atlas(FONT, FONT, ["--chars", "AVk", "--type", "msdf"])
        self.assertEqual(a.pages[0].ndim, 3)
        self.assertEqual(a.pages[0].shape[2], 3)
        self.assertIn('"type":"msdf"', a.json("atlas.png").replace(" ", ""))
        with self.assertRaises(noc.Error):
            noc.atlas(FONT, chars="A", type="msdfx")

    def target(self):
        """A 512x512 8-bit target: a ring, saved as the PNG noc edit reads."""
        y, x = np.mgrid[0:512, 0:512]
        r = np.hypot(x - 256.0, y - 280.0)
        ring = np.where((r > 90) & (r < 170), 255, 0).astype(np.uint8)
        path = os.path.join(OUT, "edit-target.png")
        Image.fromarray(ring, "L").save(path)
        return ring, path

    def test_edit_with_an_array_matches_noc_edit(self):
        bold, png = self.target()
        cli = os.path.join(OUT, "edit-cli.nocpack")
        report = os.path.join(OUT, "edit-cli.json")
        run_noc("edit", self.path, "--char", "a", "--target", png, "-o", cli, "--iterations", 2,
                "--grid", 64, "--report", report)
        seen = []
        r = noc.edit(self.pack, bold, char="a", iterations=2, grid=64, progress=seen.append)
        self.assertIsNone(r.render)
        self.assertFalse(np.array_equal(r.pack.params, self.pack.params))  # it edited
        np.testing.assert_array_equal(r.pack.params, noc.read_pack(cli).params)
        np.testing.assert_array_equal(r.pack.masks, noc.read_pack(cli).masks)
        with open(report) as f:
            rep = json.load(f)
        self.assertAlmostEqual(r.psnr_before, rep["psnr_before"], places=6)
        self.assertAlmostEqual(r.psnr_after, rep["psnr_after"], places=6)
        self.assertEqual([p.iterations for p in seen], [2] * len(seen))
        self.assertIsInstance(seen[0], noc.EditProgress)
        # Texture mode (the same target as floats): the edited render, the pack left alone.
        t = noc.edit(self.pack, bold.astype(np.float32) / np.float32(255), char="a", iterations=2,
                     grid=64, mode="texture")
        self.assertIsNone(t.pack)
        self.assertEqual((t.render.dtype, t.render.shape), (np.float32, (512, 512)))
        self.assertAlmostEqual(t.psnr_before, r.psnr_before, places=6)  # the same start
        self.assertTrue(0 <= t.render.min() and t.render.max() <= 1)
        # The pack handed in is untouched.
        np.testing.assert_array_equal(self.pack.params, noc.read_pack(self.path).params)

    def test_edit_errors(self):
        with self.assertRaises(ValueError):
            noc.edit(self.pack, np.zeros((512, 512)), iterations=1)  # neither char nor glyph
        with self.assertRaises(noc.Error) as e:
            noc.edit(self.pack, np.zeros((512, 512)), char="z", iterations=1)
        self.assertEqual(e.exception.kind, "missing glyph")
        self.assertIn("the pack has no U+007A", str(e.exception))
        with self.assertRaises(noc.Error) as e:
            noc.edit(self.pack, np.zeros((100, 100)), char="a", iterations=1)
        self.assertIn("512x512", str(e.exception))
        with self.assertRaises(ValueError):
            noc.edit(self.pack, np.zeros((512, 512, 3)), char="a", iterations=1)
        with self.assertRaises(noc.Cancelled):
            noc.edit(self.pack, np.zeros((512, 512)), char="a", iterations=30, grid=64,
                     progress=lambda p: True)

    def test_refine_matches_noc_refine(self):
        cli = os.path.join(OUT, "refine-cli.nocpack")
        run_noc("refine", self.path, "-o", cli, "--iterations", 3, "--size", 64,
                "--random-sizes", 0)
        seen = []
        mine = noc.refine(self.pack, iterations=3, size=64, random_sizes=0, progress=seen.append)
        theirs = noc.read_pack(cli)
        np.testing.assert_array_equal(mine.params, theirs.params)
        np.testing.assert_array_equal(mine.masks, theirs.masks)
        self.assertEqual(seen[-1].steps, 3)
        with self.assertRaises(noc.Error):
            noc.refine(self.pack, iterations=0)

    def test_from_arrays(self):
        same = noc.Pack.from_arrays(self.pack, params=self.pack.params, masks=self.pack.masks)
        np.testing.assert_array_equal(noc.infer(same), noc.infer(self.pack))
        # New parameters reach inference and the file.
        scaled = noc.Pack.from_arrays(self.pack, params=self.pack.params * np.float32(0.5))
        self.assertFalse(np.array_equal(noc.infer(scaled), noc.infer(self.pack)))
        path = os.path.join(OUT, "from-arrays.nocpack")
        scaled.save(path)
        np.testing.assert_array_equal(noc.read_pack(path).params, self.pack.params * 0.5)
        masks = self.pack.masks.copy()
        masks[0] = 2
        np.testing.assert_array_equal(noc.Pack.from_arrays(self.pack, masks=masks).masks, masks)
        with self.assertRaises(noc.Error):
            noc.Pack.from_arrays(self.pack, params=self.pack.params[:-1])
        bad = self.pack.params.copy()
        bad[5] = np.nan
        with self.assertRaises(noc.Error) as e:
            noc.Pack.from_arrays(self.pack, params=bad)
        self.assertIn("param 5 is not finite", str(e.exception))
        masks[1, 0, 0] = 3
        with self.assertRaises(noc.Error):
            noc.Pack.from_arrays(self.pack, masks=masks)
        with self.assertRaises(ValueError):
            noc.Pack.from_arrays(self.pack, masks=masks[:1])

    def test_textures_into_a_renderer(self):
        # Another bake's textures drawn by this pack's renderer: that bake's own render.
        other = noc.bake(FONT, "ab", **dict(QUICK, seed=11))
        r = noc.Renderer(self.pack)
        np.testing.assert_array_equal(r.textures, noc.infer(self.pack))
        mine = r.render("abba", 40)
        plain_a = r.render("a", 40)
        theirs = noc.Renderer(other).render("abba", 40)
        self.assertFalse(np.array_equal(mine, theirs))
        r.set_textures(noc.infer(other))
        np.testing.assert_array_equal(r.textures, noc.infer(other))
        np.testing.assert_array_equal(r.render("abba", 40), theirs)
        # Any array of the shape: all inside is solid ink over each glyph's texture square.
        r.set_textures(np.ones_like(r.textures))
        solid = r.render("a", 40)
        self.assertEqual(solid.shape, plain_a.shape)
        self.assertGreater(int((solid[..., 0] > 250).sum()), int((plain_a[..., 0] > 250).sum()))
        with self.assertRaises(ValueError):
            r.set_textures(np.zeros((1, 64, 64), np.float32))
        bad = np.zeros_like(r.textures)
        bad[1, 2, 3] = np.inf
        with self.assertRaises(noc.Error):
            r.set_textures(bad)

    def test_devices_match_noc_devices(self):
        listed = run_noc("devices")
        rows = re.findall(r"^  \[(\d+)\]([* ]) (.*) \(", listed, re.M)
        found = noc.devices()
        self.assertEqual([(str(d["index"]), "*" if d["default"] else " ") for d in found],
                         [(i, star) for i, star, _ in rows])
        for d, (_, _, name) in zip(found, rows):
            self.assertEqual(d["name"], name)
        self.assertEqual(sum(d["default"] for d in found), 1)


if __name__ == "__main__":
    unittest.main(verbosity=2)
