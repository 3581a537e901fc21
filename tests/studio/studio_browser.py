#!/usr/bin/env python3
"""noc studio in a real browser (headless Chromium through Selenium and chromedriver).

Starts `noc studio` on a free port over a small pack baked here, opens its page with the token
and checks: typed text renders the same pixels as `noc render` of that text and style; a node
parameter changed in the page renders as `noc render` of the changed style; a bad style file
imported shows the library's one-line error beside its node; a disc painted beside a glyph and
fitted by the edit feedback is in the pack the page saves (rendered by `noc eval` and `noc
render`); requests without the token, with a foreign Origin or Host are refused; a server killed
mid-edit leaves every file as it was. Prints the page's latency from a parameter change to the
canvas (the "100 ms" figure) and saves a screenshot of the page.

    studio_browser.py --noc build/noc --font fonts/Arimo-Regular.ttf --out SCRATCH [--screenshot PNG]

Exit 77 (ctest's skip) with a message where no browser or Selenium is installed.
"""
import argparse
import base64
import hashlib
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import urllib.error
import urllib.request

SKIP = 77


def skip(why):
    print("SKIP: " + why)
    sys.exit(SKIP)


try:
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service
    from selenium.webdriver.common.action_chains import ActionChains
    from selenium.webdriver.common.by import By
except ImportError:
    skip("python3-selenium is not installed (tools/setup.sh installs it with the full profile)")
try:
    from PIL import Image
except ImportError:
    skip("python3-pil is not installed")

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
DRIVER = shutil.which("chromedriver")
if not CHROMIUM or not DRIVER:
    skip("chromium and chromium-driver are not installed (tools/setup.sh, full profile)")

TEXT = "noc studio"
CHARS = "nocstudi"
STYLE = {"layers": [
    {"nodes": [{"type": "solid", "color": "#3050C0"}, {"type": "outline", "width": "1px"}]},
    {"nodes": [{"type": "solid", "color": "#F0E0A0"}]},
]}


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        sys.exit("FAIL: %s\n%s%s" % (" ".join(cmd), r.stdout, r.stderr))
    return r.stdout


def sha(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


class Studio:
    def __init__(self, noc, args, env):
        self.proc = subprocess.Popen([noc, "studio"] + args, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, env=env)
        deadline = time.time() + 120
        self.url = None
        while time.time() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            m = re.match(r"open (http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]+))", line.strip())
            if m:
                self.url, self.port, self.token = m.group(1), int(m.group(2)), m.group(3)
                break
        if not self.url:
            self.proc.kill()
            sys.exit("FAIL: noc studio printed no URL\n" + self.proc.stderr.read())

    def request(self, path, token=True, headers=None, data=None):
        h = dict(headers or {})
        if token:
            h.setdefault("X-Noc-Token", self.token)
        req = urllib.request.Request("http://127.0.0.1:%d%s" % (self.port, path), data=data,
                                     headers=h, method="POST" if data is not None else "GET")
        try:
            with urllib.request.urlopen(req, timeout=60) as r:
                return r.status, r.read()
        except urllib.error.HTTPError as e:
            return e.code, e.read()

    def stop(self, sig=signal.SIGTERM):
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            self.proc.wait(timeout=30)


def canvas_rgba(driver, cid="frame"):
    js = """
      const c = document.getElementById(arguments[0]);
      const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let s = ''; const step = 0x8000;
      for (let i = 0; i < d.length; i += step) s += String.fromCharCode.apply(null, d.subarray(i, i + step));
      return [c.width, c.height, btoa(s)];"""
    w, h, b64 = driver.execute_script(js, cid)
    return w, h, base64.b64decode(b64)


def png_rgba(path):
    im = Image.open(path).convert("RGBA")
    return im.size[0], im.size[1], im.tobytes()


def wait(driver, js, what, timeout=120):
    deadline = time.time() + timeout
    while time.time() < deadline:
        v = driver.execute_script("return " + js)
        if v:
            return v
        time.sleep(0.05)
    sys.exit("FAIL: timed out waiting for " + what + "; page error: " +
             str(driver.execute_script("return window.studio && window.studio.error")))


def settle(driver, renders_before):
    """Waits for a render after `renders_before` and for none to be pending."""
    wait(driver, "window.studio.renders > %d" % renders_before, "a render")
    time.sleep(0.3)
    wait(driver, "window.studio.renders === window.studio.renders", "quiet")


def compare(driver, noc, pack, style, out, name):
    path = os.path.join(out, name + ".json")
    with open(path, "w") as f:
        json.dump(style, f)
    ref = os.path.join(out, name + ".png")
    run([noc, "render", pack, "--text", TEXT, "--size", "64", "--color", "#FFFFFF",
         "--background", "#202020", "--padding", "16", "--style", path, "-o", ref])
    rw, rh, rb = png_rgba(ref)
    w, h, b = canvas_rgba(driver)
    if (w, h) != (rw, rh):
        sys.exit("FAIL: %s: the canvas is %dx%d, noc render %dx%d" % (name, w, h, rw, rh))
    differ = sum(1 for i in range(0, len(b), 4) if b[i:i + 4] != rb[i:i + 4])
    if differ:
        sys.exit("FAIL: %s: %d of %d pixels differ from noc render" % (name, differ, w * h))
    print("ok: %s: the canvas (%dx%d) equals noc render's frame" % (name, w, h))
    return b


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--noc", required=True)
    ap.add_argument("--font", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--screenshot", help="also copy the page's screenshot here")
    a = ap.parse_args()
    t_start = time.time()
    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    noc = os.path.abspath(a.noc)
    env = dict(os.environ)

    pack = os.path.join(out, "small.nocpack")
    run([noc, "bake", a.font, "--chars", CHARS, "-o", pack, "--iterations", "400", "--batch",
         "4096", "--no-error-report"])
    style_path = os.path.join(out, "style.json")
    with open(style_path, "w") as f:
        json.dump(STYLE, f)
    edited = os.path.join(out, "edited.nocpack")
    saved_style = os.path.join(out, "saved-style.json")
    print("baked %s in %.1f s" % (pack, time.time() - t_start))

    studio = Studio(noc, [pack, "--font", a.font, "--style", style_path, "-o", edited,
                          "--style-out", saved_style, "--port", "0"], env)
    driver = None
    try:
        # ---- refused requests ----------------------------------------------------------------
        checks = [
            ("no token", studio.request("/api/info", token=False), 403),
            ("a wrong token", studio.request("/api/info", headers={"X-Noc-Token": "0" * 64}), 403),
            ("the page without its token", studio.request("/", token=False), 403),
            ("a foreign Origin", studio.request("/api/save/pack", data=b"",
                                                headers={"Origin": "http://evil.example"}), 403),
            ("a foreign Host", studio.request("/api/info", headers={"Host": "evil.example:%d" % studio.port}), 421),
            ("a body too large", studio.request("/api/style/check", data=b" " * (5 << 20)), 413),
            ("the token", studio.request("/api/info"), 200),
        ]
        for what, (status, body), want in checks:
            if status != want:
                sys.exit("FAIL: a request with %s answered %d, not %d: %r" % (what, status, want, body[:200]))
            print("ok: a request with %s: %d" % (what, status))
        if os.path.exists(edited):
            sys.exit("FAIL: the refused save wrote " + edited)

        opts = webdriver.ChromeOptions()
        opts.binary_location = CHROMIUM
        for o in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                  "--window-size=1400,1200", "--force-device-scale-factor=1",
                  "--force-color-profile=srgb"):
            opts.add_argument(o)
        driver = webdriver.Chrome(service=Service(DRIVER), options=opts)
        driver.set_script_timeout(60)
        driver.get(studio.url)
        wait(driver, "window.studio && window.studio.ready && window.studio.renders > 0", "the page")

        # ---- typed text: the canvas is noc render's frame -----------------------------------
        box = driver.find_element(By.ID, "text")
        box.clear()
        n = driver.execute_script("return window.studio.renders")
        box.send_keys(TEXT)
        settle(driver, n)
        wait(driver, "document.getElementById('text').value === %s" % json.dumps(TEXT), "the text")
        n = driver.execute_script("return window.studio.renders")
        driver.execute_script("document.getElementById('padding').dispatchEvent(new Event('input'))")
        settle(driver, n)
        before = compare(driver, noc, pack, STYLE, out, "typed")

        # ---- a node parameter: the outline's width from 1 to 2 pixels (within the spread) -------------------------
        sel = '.node[data-layer="0"][data-node="1"] .param[data-key="width"] input[type=number]'
        n = driver.execute_script("return window.studio.renders")
        driver.execute_script("const e = document.querySelector(arguments[0]); e.value = 2;"
                              "e.dispatchEvent(new Event('input'));", sel)
        settle(driver, n)
        wider = json.loads(json.dumps(STYLE))
        wider["layers"][0]["nodes"][1]["width"] = "2px"
        after = compare(driver, noc, pack, wider, out, "wider")
        changed = sum(1 for i in range(0, len(after), 4) if after[i:i + 4] != before[i:i + 4]) \
            if len(after) == len(before) else -1
        if changed == 0:
            sys.exit("FAIL: the wider outline changed no pixel")
        print("ok: the outline at 2 px changed %s pixels, as noc render's" % changed)

        # ---- a bad style imported: the library's error beside its node ----------------------
        bad = os.path.join(out, "bad.json")
        with open(bad, "w") as f:
            json.dump({"layers": [{"nodes": [{"type": "solid"}, {"type": "outline", "width": "-1px"}]}]}, f)
        errors = driver.execute_script("return window.studio.errors || 0")
        driver.find_element(By.ID, "import-file").send_keys(bad)
        wait(driver, "(window.studio.errors || 0) > %d" % errors, "the import's error")
        shown = driver.find_element(By.ID, "style-error").text
        beside = driver.execute_script(
            "const e = document.querySelector('.node[data-layer=\"0\"][data-node=\"1\"] .error');"
            "return e ? e.textContent : ''")
        want = "style: layer 1, node 2 (outline): its size must be in [0, 1024] pixels"
        if shown != want or beside != want:
            sys.exit("FAIL: the bad style showed %r (beside the node: %r), want %r" % (shown, beside, want))
        # The page still holds the good style and renders it.
        if driver.execute_script("return window.studio.style.layers[0].nodes[1].width") != "2px":
            sys.exit("FAIL: the bad import replaced the page's style")
        print("ok: the bad style's error: %s" % shown)

        # ---- the 100 ms figure: a parameter change on a 40-glyph text ---------------------------
        text40 = "noc studio noc studio noc studio noc studio noc stud"
        visible = sum(1 for c in text40 if c != " ")
        n = driver.execute_script("return window.studio.renders")
        driver.execute_script("const t = document.getElementById('text'); t.value = arguments[0];"
                              "t.dispatchEvent(new Event('input'));", text40)
        settle(driver, n)
        lat = {"new": [], "cached": []}
        for width in (1.5, 1.25, 1.5, 1.25, 1.5, 1.25, 1.75, 1.5, 1.25, 1.75):
            n = driver.execute_script("return window.studio.renders")
            driver.execute_script("const e = document.querySelector(arguments[0]); e.value = arguments[1];"
                                  "e.dispatchEvent(new Event('input'));", sel, width)
            wait(driver, "window.studio.renders > %d" % n, "a render")
            last = driver.execute_script("return window.studio.last")
            lat["new" if last["built"] else "cached"].append(last["latency_ms"])
            time.sleep(0.05)
        med = lambda v: sorted(v)[len(v) // 2] if v else float("nan")
        print("figure: a parameter change on a %d-glyph text, change to canvas: %.1f ms median, "
              "%.1f ms max over %d renders that built no kernel; %d renders built one" %
              (visible, med(lat["cached"]), max(lat["cached"] or [0]), len(lat["cached"]),
               len(lat["new"])))
        if lat["new"]:
            sys.exit("FAIL: a parameter change built a kernel (%s ms)" % lat["new"])

        # ---- the scene view: noc scene's instances with the page's style ----------------------
        page_style = driver.execute_script("return window.studio.style")
        scene_style = os.path.join(out, "scene-style.json")
        with open(scene_style, "w") as f:
            json.dump(page_style, f)
        driver.execute_script("""
          const set = (id, v) => { document.getElementById(id).value = v; };
          set('scene-instances', 500); set('scene-width', 640); set('scene-height', 360);
          document.getElementById('scene-render').click();""")
        wait(driver, "(window.studio.scenes || 0) > 0", "the scene")
        ref = os.path.join(out, "scene.png")
        run([noc, "scene", pack, "--instances", "500", "--width", "640", "--height", "360",
             "--seed", "1", "--style", scene_style, "-o", ref])
        rw, rh, rb = png_rgba(ref)
        w, h, b = canvas_rgba(driver, "scene")
        differ = sum(1 for i in range(0, len(b), 4) if b[i:i + 4] != rb[i:i + 4]) if (w, h) == (rw, rh) else -1
        if differ:
            sys.exit("FAIL: the scene view (%dx%d) differs from noc scene's frame (%dx%d) in %d pixels" % (w, h, rw, rh, differ))
        timing = driver.find_element(By.ID, "scene-timing").text
        if not re.search(r"frame [0-9.]+ ms", timing):
            sys.exit("FAIL: the scene view shows no frame time: %r" % timing)
        print("ok: the scene view equals noc scene's frame; the page shows: %s" % timing)

        # ---- paint a disc beside a glyph, edit, save -------------------------------------------
        driver.execute_script("const t = document.getElementById('text'); t.value = 'noc studio';"
                              "t.dispatchEvent(new Event('input'));")
        glyph = driver.execute_script("return window.studio.info.glyphs.findIndex(g => g.text === 'i')")
        loaded = driver.execute_script("return window.studio.glyphLoaded || 0")
        driver.execute_script("const s = document.getElementById('glyph'); s.value = arguments[0];"
                              "s.dispatchEvent(new Event('change'));", glyph)
        wait(driver, "(window.studio.glyphLoaded || 0) > %d" % loaded, "the glyph's frame")
        w, h, frame = canvas_rgba(driver, "paint")
        # A spot beside the glyph: no ink within 40 px, right of the frame's middle row (the
        # painted display is dark ink on white).
        ink = lambda x, y: frame[4 * (y * 512 + x)] < 128
        cy = 256
        cx = next(x for x in range(260, 470) if not any(ink(min(511, x + dx), cy + dy)
                  for dx in range(-40, 41, 4) for dy in range(-40, 41, 4)))
        driver.execute_script("document.getElementById('brush').value = 40")
        # The stroke as the pointer events a mouse makes, at the disc's place in the canvas.
        driver.execute_script("""
          const c = document.getElementById('paint'); c.scrollIntoView();
          const r = c.getBoundingClientRect(), k = r.width / 512;
          const ev = (type, x, y) => c.dispatchEvent(new PointerEvent(type, {bubbles: true,
              clientX: r.left + x * k, clientY: r.top + y * k, pointerId: 1, isPrimary: true}));
          ev('pointerdown', arguments[0], arguments[1]);
          ev('pointermove', arguments[0] + 2, arguments[1]);
          ev('pointermove', arguments[0] - 2, arguments[1]);
          window.dispatchEvent(new PointerEvent('pointerup', {bubbles: true}));""", cx, cy)
        painted = driver.execute_script("return window.studio.painted()")
        if abs(painted - 3.14159 * 20 * 20) > 0.15 * 3.14159 * 20 * 20:
            sys.exit("FAIL: the stroke painted %d pixels, not a disc of 20 px radius" % painted)
        driver.execute_script("document.getElementById('iterations').value = 100")
        t0 = time.time()
        driver.find_element(By.ID, "run-edit").click()
        wait(driver, "window.studio.job && ['done','failed','cancelled'].includes(window.studio.job.state) && window.studio.edits > 0",
             "the edit", timeout=300)
        job = driver.execute_script("return window.studio.job")
        if job["state"] != "done":
            sys.exit("FAIL: the edit ended %s: %s" % (job["state"], job["error"]))
        print("ok: the edit (100 iterations, cache mode): PSNR %.2f dB -> %.2f dB in %.1f s" %
              (job["psnr_before"], job["psnr_after"], time.time() - t0))
        # The screenshot: the whole page, the edited glyph and the text drawn with it.
        driver.set_window_size(1400, 1560)
        driver.execute_script("window.scrollTo(0, 0)")
        time.sleep(0.3)
        driver.save_screenshot(os.path.join(out, "studio.png"))
        driver.find_element(By.ID, "save-pack").click()
        wait(driver, "window.studio.saved", "the save")
        driver.find_element(By.ID, "save-style").click()
        wait(driver, "/saved/.test(document.getElementById('style-error').textContent)", "the style's save")
        saved = json.load(open(saved_style))
        if saved["layers"][0]["nodes"][1]["width"] != "1.75px":
            sys.exit("FAIL: the saved style is not the page's: %r" % saved)

        # The saved pack draws the disc: noc eval's 512 frame of the glyph has ink there, the
        # input pack's none; noc render of the glyph has more ink.
        for p, name in ((pack, "input"), (edited, "edited")):
            run([noc, "eval", "--fonts", a.font, "--packs", p, "--chars", "i", "--infer-size",
                 "512", "--out", os.path.join(out, "eval-" + name)])
        stem = os.path.splitext(os.path.basename(a.font))[0]
        def disc_ink(name):
            im = Image.open(os.path.join(out, "eval-" + name, stem, "U+0069.png")).convert("L")
            vals = [im.getpixel((cx + dx, cy + dy)) for dx in range(-10, 11, 2) for dy in range(-10, 11, 2)]
            return sum(vals) / len(vals) / 255.0
        di, de = disc_ink("input"), disc_ink("edited")
        if not (di < 0.1 and de > 0.5):
            sys.exit("FAIL: the disc's ink: %.2f in the input pack, %.2f in the saved one" % (di, de))
        imgs = []
        for p, name in ((pack, "input"), (edited, "edited")):
            png = os.path.join(out, "i-" + name + ".png")
            run([noc, "render", p, "--font", a.font, "--text", "i", "--size", "256", "--padding", "0", "-o", png])
            imgs.append(Image.open(png).convert("L"))
        if imgs[0].size != imgs[1].size:
            sys.exit("FAIL: noc render of the saved pack is %s, of the input %s" % (imgs[1].size, imgs[0].size))
        wd = imgs[0].size[0]
        old_ink = [i for i, v in enumerate(imgs[0].getdata()) if v > 128]
        new_ink = [i for i, (u, v) in enumerate(zip(imgs[0].getdata(), imgs[1].getdata())) if v > 128 and u <= 128]
        mean_x = lambda px: sum(i % wd for i in px) / max(1, len(px))
        if len(new_ink) < 100 or mean_x(new_ink) <= mean_x(old_ink):
            sys.exit("FAIL: noc render of the saved pack's i has %d new ink pixels (at x %.0f; the "
                     "glyph's at %.0f), want a disc right of it" % (len(new_ink), mean_x(new_ink), mean_x(old_ink)))
        print("ok: the saved pack draws the disc (noc eval's frame: ink %.2f there, %.2f before; "
              "noc render at 256 px: %d new ink pixels right of the glyph, at x %.0f, the glyph at %.0f)" %
              (de, di, len(new_ink), mean_x(new_ink), mean_x(old_ink)))

        # ---- killed mid-edit: every file as it was --------------------------------------------
        files = sorted(os.listdir(out))
        hashes = {f: sha(os.path.join(out, f)) for f in files if os.path.isfile(os.path.join(out, f))}
        driver.execute_script("document.getElementById('iterations').value = 2000")
        edits = driver.execute_script("return window.studio.edits")
        driver.find_element(By.ID, "run-edit").click()
        wait(driver, "window.studio.job && window.studio.job.state === 'running' && window.studio.job.iteration > 0 && window.studio.edits === %d" % edits, "a running edit")
        # A render while the edit runs: answered from the render device, the edit still running.
        t0 = time.time()
        status, body = studio.request("/api/render", data=json.dumps({"text": "noc", "style": json.dumps(STYLE)}).encode(),
                                      headers={"Content-Type": "application/json"})
        took = time.time() - t0
        status_job, job_body = studio.request("/api/job")
        if status != 200 or json.loads(job_body)["state"] != "running":
            sys.exit("FAIL: a render during the edit answered %d (the job %s)" % (status, job_body[:200]))
        print("ok: a render during the running edit answered in %.0f ms" % (took * 1e3))
        studio.stop(signal.SIGKILL)
        after_files = sorted(os.listdir(out))
        if after_files != files or any(sha(os.path.join(out, f)) != hashes[f] for f in hashes):
            sys.exit("FAIL: killing the studio mid-edit changed the files: %s -> %s" % (files, after_files))
        print("ok: killed mid-edit, the %d files are as they were" % len(hashes))
        if a.screenshot:
            shutil.copyfile(os.path.join(out, "studio.png"), a.screenshot)

        # ---- a font instead of a pack: its --chars baked first, saved by the API ---------------
        font_pack = os.path.join(out, "from-font.nocpack")
        quick = Studio(noc, [a.font, "--chars", "ab", "--iterations", "50", "-o", font_pack,
                             "--port", "0"], env)
        try:
            status, body = quick.request("/api/info")
            glyphs = [g["text"] for g in json.loads(body)["glyphs"]] if status == 200 else []
            status_save, _ = quick.request("/api/save/pack", data=b"")
        finally:
            quick.stop()
        info = run([noc, "info", font_pack]) if os.path.exists(font_pack) else ""
        if glyphs != ["a", "b"] or status_save != 200 or "glyphs: 2" not in info:
            sys.exit("FAIL: noc studio FONT: glyphs %r, save %d, noc info: %s" % (glyphs, status_save, info))
        print("ok: noc studio FONT --chars ab baked and saved a pack of 2 glyphs")
    finally:
        if driver:
            driver.quit()
        studio.stop()
    print("passed in %.1f s" % (time.time() - t_start))


if __name__ == "__main__":
    main()
