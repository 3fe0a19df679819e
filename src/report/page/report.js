// The flypath report page (flypath compare: report/index.html; flypath render:
// index.html). Written for file:// without network: report-data.js, loaded by a
// <script> tag because Chromium refuses fetch() of file:// URLs, calls
// flypathReport() with the data flypath wrote (src/report/report_page.h). Only
// the current frame's images are requested (and a few ahead while playing),
// so a report of thousands of frames opens as fast as one of ten.
"use strict";

(function () {
  const SVG = "http://www.w3.org/2000/svg";
  const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b", "#e377c2",
                   "#17becf"];
  // Distinct dashes, so that curves that coincide (squad and squad-timed on
  // evenly spaced keys) still show both.
  const DASHES = ["", "7 4", "2 3", "10 3 2 3", "4 4", "1 5", "12 6", "3 6"];
  const PRELOAD_AHEAD = 8;

  let data = null;
  window.flypathReport = function (reportData) {
    data = reportData;
  };

  const state = {
    index: 0,         // position in data.frames
    shown: new Set(), // names of the modes on screen
    playing: false,
    playStart: 0,     // performance.now() when playing started
    playFrom: 0,      // index when playing started
    cursors: [],      // the plots' cursor lines
    dragging: null,
  };
  let frameIndex = new Map();  // frame number -> index
  let rendered = null;         // Set of rendered frame numbers, or null: all
  let motion = null;
  const preloaded = [];

  function el(tag, attributes, text) {
    const node = document.createElement(tag);
    for (const [k, v] of Object.entries(attributes || {})) node.setAttribute(k, v);
    if (text !== undefined) node.textContent = text;
    return node;
  }

  function svgEl(tag, attributes) {
    const node = document.createElementNS(SVG, tag);
    for (const [k, v] of Object.entries(attributes || {})) node.setAttribute(k, String(v));
    return node;
  }

  function colour(i) { return COLOURS[i % COLOURS.length]; }
  function dash(i) { return DASHES[i % DASHES.length]; }

  function frameTime(frame) { return data.start_time + frame / data.fps; }

  function modeIndex(name) { return data.modes.findIndex((m) => m.name === name); }

  // motion.csv as written by flypath (report/motion_report.h): one row per frame
  // and mode; columns found by name.
  function parseMotionCsv(text) {
    const lines = text.split("\n").filter((l) => l.length > 0);
    const header = lines[0].split(",");
    const column = (name) => {
      const i = header.indexOf(name);
      if (i < 0) throw new Error("motion.csv has no column '" + name + "'");
      return i;
    };
    const cTime = column("time"), cMode = column("mode");
    const cSpeed = column("angular_speed_deg_s"), cDeviation = column("deviation_deg");
    const byMode = new Map();
    for (let i = 1; i < lines.length; ++i) {
      const cells = lines[i].split(",");
      let series = byMode.get(cells[cMode]);
      if (!series) {
        series = { time: [], speed: [], deviation: [] };
        byMode.set(cells[cMode], series);
      }
      series.time.push(Number(cells[cTime]));
      series.speed.push(Number(cells[cSpeed]));
      series.deviation.push(Number(cells[cDeviation]));
    }
    return byMode;
  }

  function niceStep(range, count) {
    const raw = range / Math.max(1, count);
    const magnitude = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 2.5, 5, 10]) {
      if (m * magnitude >= raw) return m * magnitude;
    }
    return 10 * magnitude;
  }

  // As many decimals as the step needs (0.25 -> 2).
  function formatTick(v, step) {
    let digits = 0;
    while (digits < 6 && Math.abs(step * Math.pow(10, digits) -
                                  Math.round(step * Math.pow(10, digits))) > 1e-9) {
      ++digits;
    }
    return v.toFixed(digits);
  }

  // A series' colour and dashes: its own, or its mode's.
  const strokeOf = (s) => s.stroke || colour(s.colourIndex);
  const dashOf = (s) => (s.dashArray !== undefined ? s.dashArray : dash(s.colourIndex));

  // The clearance check's curve (render or compare --clearance): the distance to the
  // nearest surface per probed point, the limit, and the points inside an object on the
  // axis. Distances past ten times the limit are drawn at it, as check --plot draws them.
  function clearancePlot(figure) {
    const c = data.clearance;
    const ceiling = 10 * c.limit;
    const far = c.distance.some((d) => d !== null && d > ceiling);
    const shown = c.distance.map((d, i) => (c.inside[i] ? 0 : d === null ? null
                                                           : Math.min(d, ceiling)));
    const ends = [c.time[0], c.time[c.time.length - 1]];
    const series = [
      { name: "clearance", stroke: "#2c3e50", dashArray: "", time: c.time, values: shown },
      { name: "limit " + c.limit, stroke: "#000", dashArray: "6 4", time: ends,
        values: [c.limit, c.limit] },
    ];
    if (c.inside.some((i) => i)) {
      series.push({ name: "inside an object", stroke: "#d62728", dashArray: "", dots: true,
                    time: c.time, values: c.inside.map((i) => (i ? 0 : null)) });
    }
    linePlot(figure, "Clearance (distance to the nearest surface" +
             (far ? ", drawn at most " + ceiling : "") + ")", "scene units", series);
  }

  // A line plot over time with one curve per series, the key times marked, and a
  // cursor at the current frame; clicking or dragging moves to the nearest frame.
  function linePlot(figure, title, unit, series) {
    const W = 720, H = 230, left = 62, right = 12, top = 12, bottom = 34;
    const tMin = frameTime(data.frames[0]);
    const tMax = frameTime(data.frames[data.frames.length - 1]);
    const tSpan = tMax > tMin ? tMax - tMin : 1;
    let yMax = 0;
    for (const s of series) for (const v of s.values) if (Number.isFinite(v)) yMax = Math.max(yMax, v);
    if (yMax <= 0) yMax = 1;
    const yStep = niceStep(yMax, 5);
    yMax = Math.ceil(yMax / yStep) * yStep;
    const x = (t) => left + ((t - tMin) / tSpan) * (W - left - right);
    const y = (v) => top + (1 - v / yMax) * (H - top - bottom);

    figure.appendChild(el("figcaption", {}, title + ", " + unit));
    const svg = svgEl("svg", {
      viewBox: `0 0 ${W} ${H}`, role: "img", "aria-label": title,
      "data-t-min": tMin, "data-t-max": tMax, "data-x-left": left, "data-x-right": W - right,
    });
    const grid = svgEl("g", { class: "grid" });
    for (let v = 0; v <= yMax + yStep / 2; v += yStep) {
      grid.appendChild(svgEl("line", { x1: left, x2: W - right, y1: y(v), y2: y(v) }));
      const label = svgEl("text", { x: left - 6, y: y(v) + 4, "text-anchor": "end" });
      label.textContent = formatTick(v, yStep);
      grid.appendChild(label);
    }
    const tStep = niceStep(tSpan, 8);
    for (let t = Math.ceil(tMin / tStep) * tStep; t <= tMax + tStep * 1e-6; t += tStep) {
      const label = svgEl("text", { x: x(t), y: H - bottom + 16, "text-anchor": "middle" });
      label.textContent = formatTick(t, tStep);
      grid.appendChild(label);
    }
    const axisLabel = svgEl("text", { x: W - right, y: H - 4, "text-anchor": "end" });
    axisLabel.textContent = "time, s";
    grid.appendChild(axisLabel);
    svg.appendChild(grid);

    const keys = svgEl("g", { class: "keys" });
    data.key_times.forEach((t, i) => {
      if (t < tMin - 1e-9 || t > tMax + 1e-9) return;
      // Inside the plot area even at its edges.
      const kx = Math.min(Math.max(x(t), left + 1), W - right - 1);
      keys.appendChild(svgEl("line", { x1: kx, x2: kx, y1: top, y2: H - bottom, "data-time": t }));
      // Labels right of the line, left of it in the plot's right half.
      const onRight = kx < (left + W - right) / 2;
      const label = svgEl("text", { x: onRight ? kx + 3 : kx - 3, y: top + 10,
                                    "text-anchor": onRight ? "start" : "end" });
      label.textContent = "key " + i;
      keys.appendChild(label);
    });
    svg.appendChild(keys);

    for (const s of series) {
      // A value that is not a number (null: no surface in reach) breaks the line; `dots`
      // marks each point instead.
      let run = [];
      const flush = () => {
        if (run.length > 0) {
          svg.appendChild(svgEl("polyline", {
            class: "curve", points: run.join(" "), stroke: strokeOf(s),
            "stroke-dasharray": dashOf(s), "data-mode": s.name,
          }));
        }
        run = [];
      };
      s.values.forEach((v, i) => {
        if (v === null || !Number.isFinite(v)) {
          flush();
        } else if (s.dots) {
          svg.appendChild(svgEl("circle", {
            class: "dot", cx: x(s.time[i]).toFixed(2), cy: y(v).toFixed(2), r: 3.5,
            fill: strokeOf(s), "data-mode": s.name,
          }));
        } else {
          run.push(`${x(s.time[i]).toFixed(2)},${y(v).toFixed(2)}`);
        }
      });
      flush();
    }
    const cursor = svgEl("line", { class: "cursor", y1: top, y2: H - bottom });
    svg.appendChild(cursor);
    svg.appendChild(svgEl("rect", {
      class: "hit", x: left, y: top, width: W - left - right, height: H - top - bottom,
    }));
    state.cursors.push({ line: cursor, x });

    const frameAt = (event) => {
      const point = new DOMPoint(event.clientX, event.clientY).matrixTransform(
          svg.getScreenCTM().inverse());
      const t = tMin + ((point.x - left) / (W - left - right)) * tSpan;
      return nearestIndex(t);
    };
    svg.addEventListener("pointerdown", (event) => {
      state.dragging = svg;
      svg.setPointerCapture(event.pointerId);
      pause();
      show(frameAt(event));
    });
    svg.addEventListener("pointermove", (event) => {
      if (state.dragging === svg) show(frameAt(event), { keepHash: true });
    });
    const stop = () => {
      if (state.dragging === svg) {
        state.dragging = null;
        writeHash();
      }
    };
    svg.addEventListener("pointerup", stop);
    svg.addEventListener("pointercancel", stop);
    figure.appendChild(svg);

    const legend = el("div", { class: "legend" });
    for (const s of series) {
      const item = el("span", { class: "legend-item" });
      const swatch = svgEl("svg", { class: "swatch-line", width: 28, height: 10,
                                    viewBox: "0 0 28 10" });
      swatch.appendChild(svgEl("line", {
        x1: 0, x2: 28, y1: 5, y2: 5, stroke: strokeOf(s), "stroke-width": 2.5,
        "stroke-dasharray": dashOf(s),
      }));
      item.appendChild(swatch);
      item.appendChild(document.createTextNode(" " + s.name));
      legend.appendChild(item);
    }
    figure.appendChild(legend);
  }

  function nearestIndex(t) {
    const frame = Math.round((t - data.start_time) * data.fps);
    const first = data.frames[0], last = data.frames[data.frames.length - 1];
    const clamped = Math.min(Math.max(frame, first), last);
    if (frameIndex.has(clamped)) return frameIndex.get(clamped);
    // Frames with gaps: the closest listed one.
    let best = 0;
    data.frames.forEach((f, i) => {
      if (Math.abs(f - clamped) < Math.abs(data.frames[best] - clamped)) best = i;
    });
    return best;
  }

  // The top-down map: x to the right, z up (north, as the scenes' maps are
  // drawn: POV-Ray's frame is left-handed, so this is not a mirror image).
  function drawMap(figure) {
    const map = data.map;
    const W = 420, H = 420, pad = 28;
    let xMin = Infinity, xMax = -Infinity, zMin = Infinity, zMax = -Infinity;
    const extend = (px, pz) => {
      xMin = Math.min(xMin, px); xMax = Math.max(xMax, px);
      zMin = Math.min(zMin, pz); zMax = Math.max(zMax, pz);
    };
    map.x.forEach((px, i) => extend(px, map.z[i]));
    data.keys.forEach((k) => extend(k.position[0], k.position[2]));
    let span = Math.max(xMax - xMin, zMax - zMin);
    if (!(span > 0)) span = 1;
    const scale = (Math.min(W, H) - 2 * pad) / span;
    const cx = (xMin + xMax) / 2, cz = (zMin + zMax) / 2;
    const sx = (px) => W / 2 + (px - cx) * scale;
    const sz = (pz) => H / 2 - (pz - cz) * scale;

    figure.appendChild(el("figcaption", {}, "Top-down map (x right, z up; ticks: where " +
                                         map.modes[0].name + " looks)"));
    const svg = svgEl("svg", { viewBox: `0 0 ${W} ${H}`, role: "img", "aria-label": "top-down map" });
    const points = map.x.map((px, i) => `${sx(px).toFixed(2)},${sz(map.z[i]).toFixed(2)}`);
    svg.appendChild(svgEl("polyline", { class: "track", points: points.join(" ") }));
    data.keys.forEach((k, i) => {
      const kx = sx(k.position[0]), kz = sz(k.position[2]);
      svg.appendChild(svgEl("circle", { class: "key", cx: kx, cy: kz, r: 4 }));
      const label = svgEl("text", { class: "key-label", x: kx + 6, y: kz - 6 });
      label.textContent = String(i);
      svg.appendChild(label);
    });
    // Where the first mode looks, every few frames (about 40 ticks along the track).
    const reference = map.modes[0];
    const every = Math.max(1, Math.round(map.x.length / 40));
    const ticks = svgEl("g", { class: "ticks" });
    for (let i = 0; i < map.x.length; i += every) {
      const tx = sx(map.x[i]), tz = sz(map.z[i]);
      ticks.appendChild(svgEl("line", {
        x1: tx, y1: tz, x2: tx + reference.dx[i] * 14, y2: tz - reference.dz[i] * 14,
      }));
    }
    svg.appendChild(ticks);
    // Where a clearance check found the path closer than its limit, in red along the track.
    if (data.clearance) {
      const c = data.clearance;
      const below = (i) => c.inside[i] || (c.distance[i] !== null && c.distance[i] < c.limit);
      const close = svgEl("g", { class: "too-close" });
      for (let i = 0; i < c.time.length; ++i) {
        if (!below(i)) continue;
        const j = i + 1 < c.time.length && below(i + 1) ? i + 1 : i;
        close.appendChild(svgEl("line", { x1: sx(c.x[i]), y1: sz(c.z[i]), x2: sx(c.x[j]),
                                          y2: sz(c.z[j]) }));
      }
      svg.appendChild(close);
    }
    const cameras = svgEl("g", { class: "cameras" });
    svg.appendChild(cameras);
    figure.appendChild(svg);
    // The camera's view direction projected on the x-z plane: a full-length
    // arrow when level, shorter as it looks up or down.
    const arrowLength = 0.2 * (Math.min(W, H) - 2 * pad);
    state.drawCameras = () => {
      cameras.textContent = "";
      const i = state.index;
      const px = sx(map.x[i]), pz = sz(map.z[i]);
      map.modes.forEach((m) => {
        if (!state.shown.has(m.name)) return;
        const c = colour(modeIndex(m.name));
        cameras.appendChild(svgEl("line", {
          class: "direction", x1: px, y1: pz, x2: px + m.dx[i] * arrowLength,
          y2: pz - m.dz[i] * arrowLength, stroke: c, "stroke-dasharray": dash(modeIndex(m.name)),
          "data-mode": m.name,
        }));
      });
      cameras.appendChild(svgEl("circle", { class: "camera", cx: px, cy: pz, r: 5 }));
    };
  }

  function buildSummary(table) {
    // Deviations need a second mode.
    const columns = [
      ["mode", (r) => r.mode],
      ["peak angular speed, deg/s", (r) => r.peak_angular_speed_deg_s.toFixed(2)],
      ["at frame", (r) => r.peak_speed_frame],
      ["peak angular acceleration, deg/s\u00b2", (r) => r.peak_angular_acceleration_deg_s2.toFixed(2)],
      ["at frame", (r) => r.peak_acceleration_frame],
      ["total rotation, deg", (r) => r.total_rotation_deg.toFixed(2)],
    ];
    // The peak on-screen speed of distant objects at the picture's centre (check's judder
    // figure), marked where it is over the rule of thumb.
    if (data.summary.length > 0 && data.summary[0].peak_screen_widths_per_s !== undefined) {
      columns.push(["peak on-screen speed, picture widths/s", (r) =>
        r.peak_screen_widths_per_s.toFixed(3) +
        (r.peak_screen_widths_per_s > r.judder_limit_widths_per_s ? " (judder)" : "")]);
      columns.push(["px/frame", (r) => r.peak_screen_px_per_frame.toFixed(2)]);
    }
    if (data.modes.length > 1) {
      columns.push(["max deviation from " + data.modes[0].name + ", deg",
                    (r) => r.max_deviation_deg.toFixed(3)]);
      columns.push(["at frame", (r) => r.max_deviation_frame]);
    }
    const head = el("tr");
    for (const [title] of columns) head.appendChild(el("th", {}, title));
    table.appendChild(el("thead")).appendChild(head);
    const body = el("tbody");
    for (const row of data.summary) {
      const tr = el("tr");
      columns.forEach(([title, value], i) => {
        const v = value(row);
        const cell = el("td", { class: i === 0 ? "" : "number" });
        if (title === "at frame") {
          // A link to the frame that keeps the modes shown.
          const a = el("a", { href: "#frame=" + v }, String(v));
          a.addEventListener("click", (event) => {
            event.preventDefault();
            pause();
            show(nearestIndex(frameTime(v)));
          });
          cell.appendChild(a);
        } else {
          cell.textContent = String(v);
        }
        tr.appendChild(cell);
      });
      body.appendChild(tr);
    }
    table.appendChild(body);
  }

  // One panel per shown mode, then one heat map per shown non-reference mode.
  function buildPanels() {
    const frames = document.getElementById("frames");
    frames.textContent = "";
    state.panels = [];
    if (!data.rendered) return;
    const add = (kind, mode, folder, caption) => {
      const figure = el("figure", { class: "panel " + kind, "data-mode": mode.name });
      const img = el("img", { alt: caption, width: data.width, height: data.height, decoding: "async" });
      const missing = el("div", { class: "missing", hidden: "" }, "not rendered");
      figure.appendChild(img);
      figure.appendChild(missing);
      figure.appendChild(el("figcaption", {}, caption));
      frames.appendChild(figure);
      state.panels.push({ img, missing, folder });
    };
    for (const m of data.modes) {
      if (state.shown.has(m.name)) add("frame", m, m.frames, m.name);
    }
    for (const m of data.modes) {
      if (m.heatmap && state.shown.has(m.name)) add("heatmap", m, m.heatmap, m.heatmap_label);
    }
    sizePanels();
  }

  // Panels share one row: as wide as the frames (at least 200 px) unless the row
  // is too narrow for all of them.
  function sizePanels() {
    const frames = document.getElementById("frames");
    const count = Math.max(1, state.panels ? state.panels.length : 1);
    const gap = 12;
    const available = Math.floor((frames.clientWidth - gap * (count - 1)) / count);
    const wanted = Math.max(data.width, 200);
    const width = Math.max(64, Math.min(wanted, available));
    frames.style.setProperty("--panel-width", width + "px");
  }

  function buildModeChoice() {
    const box = document.getElementById("mode-choice");
    if (data.modes.length < 2) return;
    box.appendChild(document.createTextNode("Modes: "));
    data.modes.forEach((m, i) => {
      const label = el("label", { class: "mode-toggle" });
      const input = el("input", { type: "checkbox", value: m.name });
      input.checked = state.shown.has(m.name);
      input.addEventListener("change", () => {
        if (input.checked) state.shown.add(m.name);
        else state.shown.delete(m.name);
        buildPanels();
        show(state.index);
      });
      label.appendChild(input);
      const swatch = el("span", { class: "swatch" });
      swatch.style.background = colour(i);
      label.appendChild(swatch);
      label.appendChild(document.createTextNode(m.name + (i === 0 ? " (reference)" : "")));
      box.appendChild(label);
    });
  }

  function isRendered(frame) { return rendered === null || rendered.has(frame); }

  function show(index, options) {
    index = Math.min(Math.max(index, 0), data.frames.length - 1);
    state.index = index;
    const frame = data.frames[index];
    const file = data.frame_files[index];
    for (const p of state.panels || []) {
      const there = isRendered(frame);
      const src = p.folder + file;
      if (there && p.img.getAttribute("src") !== src) p.img.setAttribute("src", src);
      p.img.hidden = !there;
      p.missing.hidden = there;
    }
    document.getElementById("slider").value = String(index);
    document.getElementById("frame-label").textContent =
        `frame ${frame} of ${data.frames[0]}\u2013${data.frames[data.frames.length - 1]}` +
        `   t = ${frameTime(frame).toFixed(3)} s`;
    document.documentElement.dataset.frame = String(frame);
    const t = frameTime(frame);
    for (const c of state.cursors) {
      c.line.setAttribute("x1", c.x(t));
      c.line.setAttribute("x2", c.x(t));
      c.line.dataset.time = String(t);
    }
    if (state.drawCameras) state.drawCameras();
    if (!(options && options.keepHash) && !state.playing) writeHash();
  }

  function preloadAhead() {
    preloaded.length = 0;
    for (let k = 1; k <= PRELOAD_AHEAD; ++k) {
      const i = (state.index + k) % data.frames.length;
      if (!isRendered(data.frames[i])) continue;
      for (const p of state.panels || []) {
        const image = new Image();
        image.src = p.folder + data.frame_files[i];
        preloaded.push(image);
      }
    }
  }

  function tick(now) {
    if (!state.playing) return;
    const elapsed = (now - state.playStart) / 1000;
    const next = (state.playFrom + Math.floor(elapsed * data.fps)) % data.frames.length;
    if (next !== state.index) {
      show(next);
      preloadAhead();
    }
    requestAnimationFrame(tick);
  }

  function play() {
    if (state.playing || data.frames.length < 2) return;
    state.playing = true;
    state.playStart = performance.now();
    state.playFrom = state.index;
    document.getElementById("play").textContent = "Pause";
    preloadAhead();
    requestAnimationFrame(tick);
  }

  function pause() {
    if (!state.playing) return;
    state.playing = false;
    document.getElementById("play").textContent = "Play";
    writeHash();
  }

  // index.html#frame=24&modes=squad,euler
  function readHash() {
    const params = new URLSearchParams(location.hash.replace(/^#/, ""));
    const wanted = (params.get("modes") || "").split(",").filter((n) => modeIndex(n) >= 0);
    state.shown = new Set(wanted.length > 0 ? wanted : data.modes.map((m) => m.name));
    const frame = Number(params.get("frame"));
    let index = 0;
    if (params.has("frame") && Number.isInteger(frame)) index = nearestIndex(frameTime(frame));
    return index;
  }

  function fragment() {
    let text = "frame=" + data.frames[state.index];
    if (state.shown.size !== data.modes.length) {
      text += "&modes=" + data.modes.map((m) => m.name).filter((n) => state.shown.has(n)).join(",");
    }
    return text;
  }

  function writeHash() {
    const text = "#" + fragment();
    if (location.hash !== text) history.replaceState(null, "", text);
  }

  function applyHash() {
    const index = readHash();
    for (const input of document.querySelectorAll("#mode-choice input")) {
      input.checked = state.shown.has(input.value);
    }
    buildPanels();
    show(index);
  }

  function bindControls() {
    const slider = document.getElementById("slider");
    slider.max = String(data.frames.length - 1);
    slider.addEventListener("input", () => {
      pause();
      show(Number(slider.value));
    });
    const step = (delta) => {
      pause();
      show(state.index + delta);
    };
    document.getElementById("previous").addEventListener("click", () => step(-1));
    document.getElementById("next").addEventListener("click", () => step(1));
    document.getElementById("first").addEventListener("click", () => step(-data.frames.length));
    document.getElementById("last").addEventListener("click", () => step(data.frames.length));
    document.getElementById("play").addEventListener("click", () => (state.playing ? pause() : play()));
    document.addEventListener("keydown", (event) => {
      if (event.altKey || event.ctrlKey || event.metaKey) return;
      const target = event.target;
      // Text fields keep their keys; a focused button or box takes the space bar itself.
      if (target instanceof HTMLInputElement && !["range", "checkbox"].includes(target.type)) return;
      if (event.key === " " && (target instanceof HTMLButtonElement ||
                                (target instanceof HTMLInputElement && target.type === "checkbox"))) {
        return;
      }
      const actions = {
        ArrowLeft: () => step(-1), ArrowRight: () => step(1), Home: () => step(-data.frames.length),
        End: () => step(data.frames.length), " ": () => (state.playing ? pause() : play()),
      };
      const action = actions[event.key];
      if (!action) return;
      event.preventDefault();  // the slider would step a second time
      action();
    });
    window.addEventListener("hashchange", applyHash);
    window.addEventListener("resize", sizePanels);
  }

  function buildLinks() {
    const nav = document.getElementById("links");
    for (const link of data.links) {
      nav.appendChild(el("a", { href: link.href }, link.label));
    }
  }

  function start() {
    document.title = data.title;
    document.getElementById("title").textContent = data.title;
    frameIndex = new Map(data.frames.map((f, i) => [f, i]));
    rendered = data.rendered_frames ? new Set(data.rendered_frames) : null;
    buildLinks();
    const note = document.getElementById("frames-note");
    if (!data.rendered) {
      note.hidden = false;
      note.textContent = data.not_rendered_note;
    }
    motion = parseMotionCsv(data.motion_csv);
    const seriesOf = (quantity, modes) => modes.filter((m) => motion.has(m.name)).map((m) => ({
      name: m.name, colourIndex: modeIndex(m.name), time: motion.get(m.name).time,
      values: motion.get(m.name)[quantity],
    }));
    linePlot(document.getElementById("speed-plot"), "Angular speed", "deg/s",
             seriesOf("speed", data.modes));
    const deviationFigure = document.getElementById("deviation-plot");
    if (data.modes.length > 1) {
      linePlot(deviationFigure, "Deviation from " + data.modes[0].name, "deg",
               seriesOf("deviation", data.modes.slice(1)));
    } else {
      deviationFigure.remove();
    }
    // The bank of the modes that bank (follow), per frame as the motion's times.
    const banked = data.modes.filter((m) => m.bank && motion.has(m.name));
    const bankFigure = document.getElementById("bank-plot");
    if (banked.length > 0) {
      linePlot(bankFigure, "Bank (+ to the camera's right)", "deg", banked.map((m) => ({
        name: m.name, colourIndex: modeIndex(m.name), time: motion.get(m.name).time,
        values: m.bank,
      })));
    } else {
      bankFigure.remove();
    }
    const clearanceFigure = document.getElementById("clearance-plot");
    if (data.clearance && data.clearance.time.length > 0) {
      clearancePlot(clearanceFigure);
    } else {
      clearanceFigure.remove();
    }
    drawMap(document.getElementById("map"));
    buildSummary(document.getElementById("summary"));
    document.getElementById("path-name").textContent = data.path_file;
    document.getElementById("path-text").textContent = data.path_text;
    document.getElementById("check-text").textContent = data.check_text;
    const index = readHash();
    buildModeChoice();
    bindControls();
    buildPanels();
    show(index, { keepHash: true });
    document.documentElement.dataset.ready = "true";
  }

  document.addEventListener("DOMContentLoaded", () => {
    if (!data) {
      const error = document.getElementById("load-error");
      error.hidden = false;
      error.textContent = "report-data.js did not load: it belongs next to report.js.";
      console.error(error.textContent);
      return;
    }
    start();
  });
})();
