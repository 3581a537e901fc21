// noc studio's page: plain JavaScript over the studio's JSON API (docs/studio.md). The style is
// kept here as the --style JSON document; every change sends it with the text to /api/render,
// which answers raw RGBA for the canvas or {"error": "one line"} shown beside the controls.
"use strict";
(function () {
  const token = new URLSearchParams(location.search).get("token") || "";
  const $ = (id) => document.getElementById(id);
  // What the browser test reads: renders done, the last one's timings, the last error.
  const studio = (window.studio = {
    renders: 0, last: null, error: "", schema: null, style: { layers: [] }, info: null,
    edits: 0, job: null,
  });

  function api(method, path, body, type) {
    const headers = { "X-Noc-Token": token };
    if (body !== undefined) headers["Content-Type"] = type || "application/json";
    return fetch(path, { method, headers, body, cache: "no-store" });
  }
  async function apiJson(method, path, body, type) {
    const r = await api(method, path, body, type);
    const j = await r.json();
    if (!r.ok) throw new Error(j.error || ("HTTP " + r.status));
    return j;
  }

  // ---- the text render --------------------------------------------------------------------
  let inFlight = false, dirty = false, changedAt = 0;
  function requestRender() {
    if (!changedAt) changedAt = performance.now();
    if (inFlight) { dirty = true; return; }
    doRender();
  }
  async function doRender() {
    inFlight = true;
    dirty = false;
    const started = changedAt || performance.now();
    changedAt = 0;
    const body = JSON.stringify({
      text: $("text").value, size: Number($("size-number").value),
      color: $("color").value.toUpperCase(), background: $("background").value.toUpperCase(),
      padding: Number($("padding").value), style: JSON.stringify(studio.style),
    });
    try {
      const r = await api("POST", "/api/render", body);
      if (!r.ok) {
        const j = await r.json();
        showRenderError(j.error || ("HTTP " + r.status));
      } else {
        const w = Number(r.headers.get("X-Noc-Width")), h = Number(r.headers.get("X-Noc-Height"));
        const bytes = new Uint8ClampedArray(await r.arrayBuffer());
        const canvas = $("frame");
        if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
        canvas.getContext("2d").putImageData(new ImageData(bytes, w, h), 0, 0);
        const ms = performance.now() - started;
        studio.last = {
          width: w, height: h, latency_ms: ms,
          render_ms: Number(r.headers.get("X-Noc-Render-Ms")),
          frame_ms: Number(r.headers.get("X-Noc-Frame-Ms")),
          built: Number(r.headers.get("X-Noc-Built")),
        };
        studio.renders++;
        showRenderError("");
        $("timing").textContent = `${w}x${h}: ${ms.toFixed(1)} ms from the change to the canvas ` +
          `(server ${studio.last.render_ms.toFixed(1)} ms, frame ${studio.last.frame_ms.toFixed(2)} ms` +
          (studio.last.built ? "; a new shape of style graph: its kernel built in this render" : "") + ")";
      }
    } catch (e) {
      showRenderError(String(e.message || e));
    }
    inFlight = false;
    if (dirty) doRender();
  }
  function showRenderError(msg) {
    studio.error = msg;
    for (const el of document.querySelectorAll(".layer .error, .node .error")) el.textContent = "";
    $("render-error").textContent = "";
    $("style-error").textContent = "";
    if (!msg) { studio.errors = (studio.errors || 0); return; }
    studio.errors = (studio.errors || 0) + 1;
    // The library names the place: "style: layer 2, node 1 (outline): ...".
    const m = /^style: layer (\d+)(?:, node (\d+))?/.exec(msg);
    if (m) {
      const sel = m[2] ? `.node[data-layer="${m[1] - 1}"][data-node="${m[2] - 1}"] .error`
                       : `.layer[data-layer="${m[1] - 1}"] > .error`;
      const el = document.querySelector(sel);
      if (el) el.textContent = msg;
      $("style-error").textContent = msg;
    } else if (/^style/.test(msg)) {
      $("style-error").textContent = msg;
    } else {
      $("render-error").textContent = msg;
    }
  }

  // ---- the style's layers and nodes ------------------------------------------------------
  function kindOf(type) { return studio.schema.nodes.find((n) => n.type === type); }
  function parseLength(v) {
    if (typeof v === "number") return { value: v, unit: "px" };
    const m = /^\s*(-?[0-9.eE+-]+)\s*(px|em)\s*$/.exec(String(v));
    return m ? { value: Number(m[1]), unit: m[2] } : { value: 0, unit: "px" };
  }
  function lengthText(l) { return l.unit === "em" ? `${l.value}em` : `${l.value}px`; }
  function el(tag, attrs, ...kids) {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) {
      if (k === "class") e.className = v; else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
      else e.setAttribute(k, v);
    }
    for (const k of kids) e.append(k);
    return e;
  }
  function changed() { requestRender(); syncJson(); if ($("scene-live").checked) requestScene(); }
  function rebuild() { renderLayers(); changed(); }

  function numberControl(value, range, step, set) {
    const slider = el("input", { type: "range", min: range[0], max: range[1], step: step });
    const box = el("input", { type: "number", step: step });
    slider.value = value; box.value = value;
    slider.addEventListener("input", () => { box.value = slider.value; set(Number(slider.value)); });
    box.addEventListener("input", () => { if (box.value !== "") { slider.value = box.value; set(Number(box.value)); } });
    return [slider, box];
  }
  function stepOf(range) { const span = range[1] - range[0]; return span > 100 ? 1 : span > 10 ? 0.1 : 0.01; }
  function colorControl(value, set) {
    const s = typeof value === "string" ? value : "#FFFFFFFF";
    const rgb = el("input", { type: "color" });
    rgb.value = s.slice(0, 7).toLowerCase();
    const alpha = el("input", { type: "range", min: 0, max: 255, step: 1, title: "alpha" });
    alpha.value = s.length === 9 ? parseInt(s.slice(7, 9), 16) : 255;
    const emit = () => {
      const a = Number(alpha.value);
      set(rgb.value.toUpperCase() + (a === 255 ? "" : a.toString(16).padStart(2, "0").toUpperCase()));
    };
    rgb.addEventListener("input", emit);
    alpha.addEventListener("input", emit);
    return [rgb, alpha];
  }
  function paramControl(node, p) {
    const has = Object.prototype.hasOwnProperty.call(node, p.key);
    const set = (v) => { node[p.key] = v; changed(); };
    const row = el("div", { class: "param", "data-key": p.key }, el("span", { class: "key" }, p.key));
    const range = p.slider || [p.min, p.max];
    switch (p.type) {
      case "color": {
        if (!has) node[p.key] = "#FFFFFF";
        row.append(...colorControl(node[p.key], set));
        break;
      }
      case "length": {
        const l = has ? parseLength(node[p.key]) : { value: p.default, unit: "px" };
        if (!has) node[p.key] = lengthText(l);
        const unit = el("select", {}, el("option", {}, "px"), el("option", {}, "em"));
        unit.value = l.unit;
        const [slider, box] = numberControl(l.value, l.unit === "em" ? [0, 1] : range, l.unit === "em" ? 0.005 : 0.25,
          (v) => { l.value = v; set(lengthText(l)); });
        unit.addEventListener("change", () => { l.unit = unit.value; set(lengthText(l)); renderLayers(); });
        row.append(slider, box, unit);
        break;
      }
      case "offset": {
        const v = has && Array.isArray(node[p.key]) ? node[p.key].map(parseLength) : [{ value: 2, unit: "px" }, { value: 2, unit: "px" }];
        node[p.key] = v.map(lengthText);
        v.forEach((l, i) => {
          const [slider, box] = numberControl(l.value, l.unit === "em" ? [-1, 1] : range, l.unit === "em" ? 0.005 : 0.25,
            (x) => { l.value = x; set(v.map(lengthText)); });
          row.append(i ? "down" : "right", slider, box);
        });
        break;
      }
      case "number":
      case "seed": {
        const value = has ? node[p.key] : p.default;
        row.append(...numberControl(value, range, p.type === "seed" ? 1 : stepOf(range), set));
        break;
      }
      case "scale": {
        const value = has ? (Array.isArray(node[p.key]) ? node[p.key][0] : node[p.key]) : p.default;
        row.append(...numberControl(value, range, stepOf(range) / 10, set));
        break;
      }
      case "vec2":
      case "vec3": {
        const n = p.type === "vec2" ? 2 : 3;
        const v = has && Array.isArray(node[p.key]) ? node[p.key].slice() : (p.key === "light" ? [-1, -1, 1] : new Array(n).fill(p.default));
        v.forEach((x, i) => {
          const box = el("input", { type: "number", step: 0.05 });
          box.value = x;
          box.addEventListener("input", () => { v[i] = Number(box.value); set(v.slice()); });
          row.append(box);
        });
        break;
      }
      case "unit":
      case "space": {
        const s = el("select", {}, ...p.values.map((v) => el("option", {}, v)));
        s.value = has ? node[p.key] : p.values[0];
        s.addEventListener("change", () => set(s.value));
        row.append(s);
        break;
      }
      case "file": {
        // The images of the --style file's folder (the one place the page may read from).
        const pick = el("select", {}, el("option", { value: "" }, "(image)"),
          ...(studio.images || []).map((f) => el("option", { value: f }, f)));
        const box = el("input", { type: "text", placeholder: "image in the --style folder" });
        box.value = pick.value = has ? node[p.key] : "";
        pick.addEventListener("change", () => { box.value = pick.value; set(pick.value); });
        box.addEventListener("change", () => set(box.value));
        row.append(pick, box);
        break;
      }
      case "stops": {
        if (!has) node[p.key] = [[0, "#FFFFFF"], [1, "#000000"]];
        const stops = node[p.key];
        stops.forEach((s, i) => {
          const at = Array.isArray(s) ? s[0] : s.at, color = Array.isArray(s) ? s[1] : s.color;
          const pos = el("input", { type: "number", step: 0.05 });
          pos.value = at;
          const put = (a, c) => { stops[i] = [a, c]; changed(); };
          let cur = [at, color];
          pos.addEventListener("input", () => { cur[0] = Number(pos.value); put(cur[0], cur[1]); });
          const [rgb, alpha] = colorControl(color, (c) => { cur[1] = c; put(cur[0], c); });
          const rm = el("button", { onclick: () => { stops.splice(i, 1); rebuild(); } }, "−");
          row.append(el("span", { class: "stop" }, pos, rgb, alpha, rm));
        });
        row.append(el("button", { onclick: () => { const last = stops[stops.length - 1]; stops.push([(Array.isArray(last) ? last[0] : last.at) + 0.5, "#808080"]); rebuild(); } }, "+ stop"));
        break;
      }
      default:
        row.append(JSON.stringify(node[p.key]));
    }
    return row;
  }

  function renderLayers() {
    const box = $("layers");
    box.textContent = "";
    const layers = studio.style.layers || [];
    layers.forEach((layer, li) => {
      const blend = el("select", { "data-role": "blend" }, ...studio.schema.blend.map((b) => el("option", {}, b)));
      blend.value = layer.blend || "over";
      blend.addEventListener("change", () => { layer.blend = blend.value; changed(); });
      const [opacity, opacityBox] = numberControl(layer.opacity === undefined ? 1 : layer.opacity, [0, 1], 0.01,
        (v) => { layer.opacity = v; changed(); });
      const move = (d) => { const j = li + d; if (j < 0 || j >= layers.length) return; [layers[li], layers[j]] = [layers[j], layers[li]]; rebuild(); };
      const addType = el("select", {}, ...studio.schema.nodes.map((n) => el("option", {}, n.type)));
      const div = el("div", { class: "layer", "data-layer": li },
        el("div", { class: "layer-head" }, `layer ${li + 1}`, el("span", { class: "key" }, "blend"), blend,
          el("span", { class: "key" }, "opacity"), opacity, opacityBox,
          el("button", { onclick: () => move(-1), title: "further back" }, "↑"),
          el("button", { onclick: () => move(1), title: "further front" }, "↓"),
          el("button", { onclick: () => { layers.splice(li, 1); rebuild(); } }, "remove")),
        el("div", { class: "error" }));
      (layer.nodes || []).forEach((node, ni) => {
        const kind = kindOf(node.type);
        const type = el("select", { "data-role": "type" }, ...studio.schema.nodes.map((n) => el("option", {}, n.type)));
        type.value = node.type;
        type.addEventListener("change", () => { layer.nodes[ni] = { type: type.value }; rebuild(); });
        const nd = el("div", { class: "node " + (kind ? kind.role : ""), "data-layer": li, "data-node": ni },
          el("div", { class: "param" }, el("span", { class: "key" }, `node ${ni + 1}`), type,
            el("button", { onclick: () => { if (ni > 0) { [layer.nodes[ni - 1], layer.nodes[ni]] = [layer.nodes[ni], layer.nodes[ni - 1]]; rebuild(); } } }, "↑"),
            el("button", { onclick: () => { layer.nodes.splice(ni, 1); rebuild(); } }, "remove")));
        if (kind) for (const p of kind.params) nd.append(paramControl(node, p));
        nd.append(el("div", { class: "error" }));
        div.append(nd);
      });
      div.append(el("div", { class: "param" }, addType,
        el("button", { onclick: () => { layer.nodes = layer.nodes || []; layer.nodes.push(newNode(addType.value)); rebuild(); } }, "add node")));
      box.append(div);
    });
  }
  function newNode(type) {
    const node = { type };
    const kind = kindOf(type);
    for (const p of kind.params) if (p.required) node[p.key] = p.type === "stops" ? [[0, "#FFFFFF"], [1, "#000000"]]
      : p.type === "length" ? `${p.default}px` : "";
    return node;
  }
  function syncJson() { $("style-json").value = JSON.stringify(studio.style, null, 2); }
  async function importText(text) {
    // Checked by the library first: a bad file leaves the page's style as it was.
    try {
      await apiJson("POST", "/api/style/check", text);
      studio.style = JSON.parse(text);
      renderLayers();
      changed();
    } catch (e) {
      showRenderError(String(e.message || e));
    }
  }

  // ---- the scene view: noc scene's instances with the style, and its frame time ------------
  let sceneBusy = false, sceneDirty = false;
  function requestScene() { if (sceneBusy) { sceneDirty = true; return; } renderScene(); }
  async function renderScene() {
    sceneBusy = true;
    sceneDirty = false;
    const num = (id) => Number($(id).value);
    const body = JSON.stringify({
      instances: num("scene-instances"), seed: num("scene-seed"), width: num("scene-width"),
      height: num("scene-height"), min_size: num("scene-min"), max_size: num("scene-max"),
      rotate: $("scene-rotate").checked, style: JSON.stringify(studio.style),
    });
    try {
      const r = await api("POST", "/api/scene", body);
      if (!r.ok) { $("scene-error").textContent = (await r.json()).error; }
      else {
        const w = Number(r.headers.get("X-Noc-Width")), h = Number(r.headers.get("X-Noc-Height"));
        const bytes = new Uint8ClampedArray(await r.arrayBuffer());
        const c = $("scene");
        if (c.width !== w || c.height !== h) { c.width = w; c.height = h; }
        c.getContext("2d").putImageData(new ImageData(bytes, w, h), 0, 0);
        const f = Number(r.headers.get("X-Noc-Frame-Ms")), b = Number(r.headers.get("X-Noc-Bin-Ms"));
        studio.scene = { width: w, height: h, frame_ms: f, built: Number(r.headers.get("X-Noc-Built")) };
        studio.scenes = (studio.scenes || 0) + 1;
        $("scene-error").textContent = "";
        $("scene-timing").textContent = `${num("scene-instances")} instances, ${w}x${h}: frame ${f.toFixed(2)} ms ` +
          `(binning ${b.toFixed(2)} ms, shading ${(f - b).toFixed(2)} ms; ${(1000 / f).toFixed(1)} FPS)` +
          (studio.scene.built ? `; the style's kernel built in this request (${Number(r.headers.get("X-Noc-Render-Ms")).toFixed(0)} ms)` : "");
      }
    } catch (e) { $("scene-error").textContent = String(e.message || e); }
    sceneBusy = false;
    if (sceneDirty) renderScene();
  }
  $("scene-render").addEventListener("click", requestScene);

  // ---- painting and the edit -------------------------------------------------------------
  const N = 512;
  let base = new Uint8Array(N * N), mask = new Int8Array(N * N), history = [];
  function composite() {
    const t = new Uint8Array(N * N);
    for (let i = 0; i < t.length; i++) t[i] = mask[i] > 0 ? 255 : mask[i] < 0 ? 0 : base[i];
    return t;
  }
  function drawPaint(overlay) {
    const ctx = $("paint").getContext("2d");
    const img = ctx.createImageData(N, N);
    const src = overlay || null;
    for (let i = 0; i < N * N; i++) {
      const v = src ? src[i] : base[i];
      let r = 255 - v, g = 255 - v, b = 255 - v;
      if (!src && mask[i] > 0) { r = 200; g = 30; b = 40; }
      if (!src && mask[i] < 0) { r = 255; g = 220; b = 120; }
      img.data[4 * i] = r; img.data[4 * i + 1] = g; img.data[4 * i + 2] = b; img.data[4 * i + 3] = 255;
    }
    ctx.putImageData(img, 0, 0);
  }
  async function loadGlyph() {
    const g = $("glyph").value;
    const r = await api("GET", `/api/glyph?glyph=${g}`);
    if (!r.ok) { $("edit-error").textContent = (await r.json()).error; return; }
    base = new Uint8Array(await r.arrayBuffer());
    mask = new Int8Array(N * N);
    history = [];
    drawPaint();
    studio.glyphLoaded = (studio.glyphLoaded || 0) + 1;
  }
  function stamp(x, y) {
    const rad = Number($("brush").value) / 2, v = document.querySelector("input[name=tool]:checked").value === "erase" ? -1 : 1;
    for (let j = Math.max(0, Math.floor(y - rad)); j <= Math.min(N - 1, Math.ceil(y + rad)); j++)
      for (let i = Math.max(0, Math.floor(x - rad)); i <= Math.min(N - 1, Math.ceil(x + rad)); i++)
        if ((i + 0.5 - x) ** 2 + (j + 0.5 - y) ** 2 <= rad * rad) mask[j * N + i] = v;
  }
  let painting = false;
  const paint = $("paint");
  const at = (e) => { const r = paint.getBoundingClientRect(); return [(e.clientX - r.left) * N / r.width, (e.clientY - r.top) * N / r.height]; };
  paint.addEventListener("pointerdown", (e) => {
    painting = true; history.push(mask.slice()); if (history.length > 30) history.shift();
    stamp(...at(e)); drawPaint();
  });
  paint.addEventListener("pointermove", (e) => { if (painting) { stamp(...at(e)); drawPaint(); } });
  window.addEventListener("pointerup", () => { painting = false; });
  $("undo").addEventListener("click", () => { if (history.length) { mask = history.pop(); drawPaint(); } });
  $("clear").addEventListener("click", () => { history.push(mask.slice()); mask = new Int8Array(N * N); drawPaint(); });
  $("glyph").addEventListener("change", loadGlyph);

  async function runEdit() {
    $("edit-error").textContent = "";
    const q = `glyph=${$("glyph").value}&mode=${$("edit-mode").value}&iterations=${$("iterations").value}`;
    let job;
    try {
      job = (await apiJson("POST", "/api/edit?" + q, composite(), "application/octet-stream")).job;
    } catch (e) { $("edit-error").textContent = String(e.message || e); return; }
    $("cancel-edit").disabled = false;
    $("cancel-edit").dataset.job = job;
    for (;;) {
      const s = await apiJson("GET", `/api/job?id=${job}`);
      studio.job = s;
      $("edit-status").textContent = s.state === "done"
        ? `done in ${s.seconds.toFixed(1)} s: PSNR against the painted target ${s.psnr_before.toFixed(2)} dB before, ${s.psnr_after.toFixed(2)} dB after`
        : `${s.state}: iteration ${s.iteration}/${s.iterations}, loss ${s.loss.toPrecision(4)}` +
          (s.psnr_before ? `; PSNR against the painted target before: ${s.psnr_before.toFixed(2)} dB` : "");
      if (s.state === "failed") $("edit-error").textContent = s.error;
      if (!["queued", "running"].includes(s.state)) break;
      await new Promise((r) => setTimeout(r, 200));
    }
    $("cancel-edit").disabled = true;
    if (studio.job.state === "done") {
      if ($("edit-mode").value === "texture") {
        const r = await api("GET", "/api/job/texture");
        if (r.ok) drawPaint(new Uint8Array(await r.arrayBuffer()));
      } else {
        await loadGlyph();
        requestRender();
      }
    }
    studio.edits++;
  }
  $("run-edit").addEventListener("click", runEdit);
  $("cancel-edit").addEventListener("click", () => api("POST", `/api/job/cancel?id=${$("cancel-edit").dataset.job}`));
  $("save-pack").addEventListener("click", async () => {
    try { $("edit-status").textContent = "saved " + (await apiJson("POST", "/api/save/pack")).path; studio.saved = true; }
    catch (e) { $("edit-error").textContent = String(e.message || e); }
  });
  $("save-style").addEventListener("click", async () => {
    try { $("style-error").textContent = ""; $("style-error").textContent = "saved " + (await apiJson("POST", "/api/save/style", JSON.stringify(studio.style, null, 2))).path; }
    catch (e) { $("style-error").textContent = String(e.message || e); }
  });

  // ---- wiring --------------------------------------------------------------------------------
  $("size").addEventListener("input", () => { $("size-number").value = $("size").value; requestRender(); });
  $("size-number").addEventListener("input", () => { $("size").value = $("size-number").value; requestRender(); });
  for (const id of ["text", "color", "background", "padding"]) $(id).addEventListener("input", requestRender);
  $("add-layer").addEventListener("click", () => { studio.style.layers.push({ nodes: [{ type: "solid", color: "#FFFFFF" }] }); rebuild(); });
  $("export-style").addEventListener("click", () => {
    const a = el("a", { href: URL.createObjectURL(new Blob([JSON.stringify(studio.style, null, 2)], { type: "application/json" })), download: "style.json" });
    a.click();
  });
  $("import-file").addEventListener("change", async (e) => { const f = e.target.files[0]; if (f) importText(await f.text()); e.target.value = ""; });
  $("apply-json").addEventListener("click", () => importText($("style-json").value));
  studio.importText = importText;
  studio.painted = () => mask.reduce((n, v) => n + (v > 0 ? 1 : 0), 0);

  (async function start() {
    try {
      studio.schema = await apiJson("GET", "/api/style/schema");
      studio.info = await apiJson("GET", "/api/info");
      studio.style = await apiJson("GET", "/api/style");
      studio.images = (await apiJson("GET", "/api/style/images")).images;
      if (!Array.isArray(studio.style.layers)) studio.style.layers = [];
    } catch (e) { $("render-error").textContent = String(e.message || e); return; }
    $("pack-name").textContent = studio.info.pack;
    $("status").textContent = "saves: " + (studio.info.pack_out || "(no -o)") + ", " + (studio.info.style_out || "(no --style-out)");
    for (const g of studio.info.glyphs)
      $("glyph").append(el("option", { value: g.index }, g.text ? `${g.text} (glyph ${g.index})` : `glyph ${g.index}`));
    // The text starts as the pack's characters (any other text may name glyphs it lacks).
    const chars = studio.info.glyphs.map((g) => g.text).filter((t) => t).slice(0, 24).join("");
    if (chars) $("text").value = chars;
    renderLayers();
    syncJson();
    requestRender();
    loadGlyph();
    studio.ready = true;
  })();
})();
