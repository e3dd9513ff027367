/* The book's live "Play" widgets: controls, SVG drawing, results as text.
 *
 * Every number comes from window.R1GEN, the functions that tools/jsgen.py
 * prints from the robotics1 package's sympy expressions at build time, with
 * the package's tolerances (R1GEN.consts) and the notebook's own controls
 * (R1GEN.specs: labels, ranges, steps of the ipywidgets cell). This file only
 * wires controls to those functions, picks the branch the package's
 * classification picks, formats and draws. No kinematics is written here.
 *
 * Try first: a widget starts at the middle of its controls' ranges, not at
 * the exam's data, so it shows no exam answer before the reader's own try.
 */
(function () {
"use strict";
const G = window.R1GEN;
const SVGNS = "http://www.w3.org/2000/svg";

// ------------------------------------------------------------------ helpers
function el(tag, attrs, parent, text) {
  const e = tag.startsWith("svg:") ? document.createElementNS(SVGNS, tag.slice(4))
                                   : document.createElement(tag);
  for (const k in attrs || {}) { e.setAttribute(k, attrs[k]); }
  if (text !== undefined) { e.textContent = text; }
  if (parent) { parent.appendChild(e); }
  return e;
}
function fixed(x, d) {                 // Python's f"{x:.{d}f}" (same rounding of the double)
  return x.toFixed(d);
}
function general(x, p) {               // Python's f"{x:.{p}g}"
  if (x === 0) { return "0"; }
  const e = Math.floor(Math.log10(Math.abs(x)));
  let s = x.toExponential(p - 1);
  const exp = parseInt(s.split("e")[1], 10);
  if (exp < -4 || exp >= p) {
    let [m, ee] = s.split("e");
    if (m.includes(".")) { m = m.replace(/0+$/, "").replace(/\.$/, ""); }
    const n = parseInt(ee, 10);
    return m + "e" + (n < 0 ? "-" : "+") + String(Math.abs(n)).padStart(2, "0");
  }
  s = x.toFixed(Math.max(0, p - 1 - exp));
  if (s.includes(".")) { s = s.replace(/0+$/, "").replace(/\.$/, ""); }
  void e;
  return s;
}
function expo(x, d) {                  // Python's f"{x:.{d}e}"
  const [m, ee] = x.toExponential(d).split("e");
  const n = parseInt(ee, 10);
  return m + "e" + (n < 0 ? "-" : "+") + String(Math.abs(n)).padStart(2, "0");
}
function snap(v, spec) {
  const k = Math.round((v - spec.min) / spec.step);
  return Math.min(spec.max, Math.max(spec.min, spec.min + k * spec.step));
}
function wrap(a) { return Math.atan2(Math.sin(a), Math.cos(a)); }
function col(T, k) { return [T[0][k], T[1][k], T[2][k]]; }
function pos(T) { return col(T, 3); }

// ------------------------------------------------------------------ controls
// One control per argument of the notebook's interact(); value() gives the
// number (or option) the notebook's function would receive.
function buildControls(root, name, onChange) {
  const specs = G.specs[name];
  const box = el("div", { class: "r1-controls" }, root);
  const controls = {};
  for (const key of Object.keys(specs)) {
    const spec = specs[key];
    const id = `r1-${name}-${key}`;
    const row = el("div", { class: "r1-control" }, box);
    el("label", { for: id }, row, spec.label);
    let input, out = null;
    if (spec.kind === "dropdown") {
      input = el("select", { id: id }, row);
      spec.options.forEach((opt, i) => el("option", { value: String(i) }, input, opt[0]));
    } else {
      input = el("input", { id: id, type: "range", min: String(spec.min), max: String(spec.max),
                            step: String(spec.step) }, row);
      out = el("output", { for: id, "aria-hidden": "true" }, row);
    }
    const c = {
      spec: spec, input: input,
      value() {
        if (spec.kind === "dropdown") { return spec.options[parseInt(input.value, 10)][1]; }
        const v = parseFloat(input.value);
        return spec.kind === "logslider" ? Math.pow(spec.base, v) : v;
      },
      show() {
        if (!out) { return; }
        const v = this.value();
        // the slider's own rounding can leave -2e-16 for 0: show the step's precision
        const text = Math.abs(v) < 1e-9 * (spec.step || 1) ? "0" : general(v, spec.kind === "logslider" ? 3 : 4);
        out.textContent = text;
        input.setAttribute("aria-valuetext", text);
      },
    };
    input.addEventListener("input", () => { c.show(); onChange(); });
    controls[key] = c;
  }
  return controls;
}
function startAtMiddle(controls, overrides) {
  for (const key in controls) {
    const c = controls[key], s = c.spec;
    if (overrides && key in overrides) { c.input.value = String(overrides[key]); }
    else if (s.kind === "dropdown") { c.input.value = "0"; }
    else { c.input.value = String(snap((s.min + s.max) / 2, s)); }
    c.show();
  }
}
function values(controls) {
  const v = {};
  for (const k in controls) { v[k] = controls[k].value(); }
  return v;
}

// ------------------------------------------------------------------ results as text
// A result line: <dt>name</dt><dd data-r1="key">text</dd>; the browser tests read data-r1.
function resultList(root) {
  const dl = el("dl", { class: "r1-results", "aria-live": "polite" }, root);
  const rows = {};
  return {
    set(key, label, text) {
      if (!rows[key]) {
        el("dt", {}, dl, label);
        rows[key] = el("dd", { "data-r1": key }, dl);
      }
      rows[key].textContent = text;
    },
    clear() { dl.textContent = ""; for (const k in rows) { delete rows[k]; } },
  };
}
// printing.matrix_text: each entry at d decimals in a column of width d + 4 (-0 shown as 0), numpy's brackets
function numberText(x, d) {           // printing.number_text: d decimals, -0.0000 shown as 0.0000
  const t = fixed(x, d);
  return /^-0\.?0*$/.test(t) ? t.slice(1) : t;
}
function matrixText(M, d) {
  const entry = x => numberText(x, d).padStart(d + 4);
  return "[" + M.map(r => "[" + r.map(entry).join(" ") + "]").join("\n ") + "]";
}
// A template of the package's describe texts (Python's str.format fields, {name}) filled.
function fill(template, fields) { return template.replace(/\{(\w+)\}/g, (_, k) => fields[k]); }
function vecText(v, d) { return "(" + v.map(x => fixed(x + 0, d)).join(", ") + ")"; }

// ------------------------------------------------------------------ drawing
function svgBox(root, w, h, label) {
  const svg = el("svg:svg", { class: "r1-figure", viewBox: `0 0 ${w} ${h}`, width: String(w), height: String(h),
                              role: "img", "aria-label": label }, root);
  keepLegible(svg, w);
  return svg;
}
// Labels legible at the size shown: a figure that shrinks to a phone's column draws its labels
// larger in its own units (the CSS variable --r1-label-size, read by .r1-label), so that they
// show at 11.5 CSS px or more (12 px at the figure's full size); again when its size changes.
function keepLegible(svg, w) {
  if (!svg.getBoundingClientRect || !svg.style) { return; }
  const fit = () => {
    const shown = svg.getBoundingClientRect().width;
    if (shown > 0) { svg.style.setProperty("--r1-label-size", `${Math.max(12, 11.5 * w / shown).toFixed(2)}px`); }
  };
  if (typeof ResizeObserver !== "undefined") { new ResizeObserver(fit).observe(svg); }
  fit();
}
// 2D: world (x, y) to pixels with a fixed window.
function view2d(svg, win, w, h) {
  const [x0, x1, y0, y1] = win, s = Math.min(w / (x1 - x0), h / (y1 - y0));
  return { x: x => (x - x0) * s, y: y => h - (y - y0) * s, s: s, svg: svg };
}
// 3D: orthographic projection with azimuth/elevation, drag (or arrow keys) to rotate.
function view3d(svg, w, h, scale, center, onTurn) {
  const v = { azim: -0.9, elev: 0.5, w: w, h: h, scale: scale, center: center };
  v.project = p => {
    const x = p[0] - center[0], y = p[1] - center[1], z = p[2] - center[2];
    const ca = Math.cos(v.azim), sa = Math.sin(v.azim), ce = Math.cos(v.elev), se = Math.sin(v.elev);
    const u = -sa * x + ca * y;                       // screen right
    const up = -se * (ca * x + sa * y) + ce * z;      // screen up
    return [w / 2 + scale * u, h / 2 - scale * up];
  };
  svg.setAttribute("tabindex", "0");
  svg.setAttribute("aria-roledescription", "3D view, drag or use the arrow keys to turn");
  let drag = null;
  svg.addEventListener("pointerdown", e => { drag = [e.clientX, e.clientY]; svg.setPointerCapture(e.pointerId); });
  svg.addEventListener("pointermove", e => {
    if (!drag) { return; }
    v.azim -= (e.clientX - drag[0]) * 0.01;
    v.elev = Math.max(-1.5, Math.min(1.5, v.elev + (e.clientY - drag[1]) * 0.01));
    drag = [e.clientX, e.clientY];
    onTurn();
  });
  svg.addEventListener("pointerup", () => { drag = null; });
  svg.addEventListener("keydown", e => {
    const turn = { ArrowLeft: [0.1, 0], ArrowRight: [-0.1, 0], ArrowUp: [0, 0.1], ArrowDown: [0, -0.1] }[e.key];
    if (!turn) { return; }
    e.preventDefault();
    v.azim += turn[0];
    v.elev = Math.max(-1.5, Math.min(1.5, v.elev + turn[1]));
    onTurn();
  });
  return v;
}
// A layer of an SVG that is redrawn whole: a <g> emptied on each draw.
function layer(svg) {
  const g = el("svg:g", {}, svg);
  return { g: g, clear() { g.textContent = ""; } };
}
function line3(v, g, a, b, cls) {
  const p = v.project(a), q = v.project(b);
  el("svg:line", { x1: p[0].toFixed(1), y1: p[1].toFixed(1), x2: q[0].toFixed(1), y2: q[1].toFixed(1), class: cls }, g);
}
function poly3(v, g, pts, cls, closed) {
  const d = pts.map((p, i) => { const q = v.project(p); return (i ? "L" : "M") + q[0].toFixed(1) + " " + q[1].toFixed(1); }).join("");
  el("svg:path", { d: d + (closed ? "Z" : ""), class: cls }, g);
}
function label3(v, g, p, text, cls) {
  const q = v.project(p);
  el("svg:text", { x: q[0].toFixed(1), y: q[1].toFixed(1), class: cls || "r1-label" }, g, text);
}
function frame3(v, g, T, len, name) {
  const o = pos(T);
  ["r1-x", "r1-y", "r1-z"].forEach((cls, k) => {
    const a = col(T, k), tip = [o[0] + len * a[0], o[1] + len * a[1], o[2] + len * a[2]];
    line3(v, g, o, tip, "r1-axis " + cls);
    if (name) { label3(v, g, tip, "xyz"[k] + "_" + name, "r1-label " + cls); }
  });
}
// A 3D scene redrawn: the layer cleared, the ground (a square of half side
// `half` on z = 0) and the fixed frame at its centre; returns the layer's group.
function scene3(v, lay, half, name) {
  lay.clear();
  const g = lay.g;
  poly3(v, g, [[-half, -half, 0], [half, -half, 0], [half, half, 0], [-half, half, 0]], "r1-ground", true);
  frame3(v, g, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], 0.8, name);
  return g;
}
function add(a, b, s) { return [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]]; }

// ------------------------------------------------------------------ the exercises' scenes
// Each draws one exercise's figure from its state; the widgets below and the Practice page's
// figures (R1Live.figure) call the same ones.
const SCENES = {
  // Exercise 1: the fixed frame (grey) and the rotated frames [[R, name], ...]
  ex1(v3, lay, frames) {
    lay.clear();
    frame3(v3, lay.g, [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]], 1.0, "w");
    lay.g.querySelectorAll(".r1-axis").forEach(e => e.classList.add("r1-grey"));
    for (const [R, name] of frames) { frame3(v3, lay.g, R.map(r => [...r, 0]), 1.0, name); }
  },
  // Exercise 2: the cylinder (height h, radius r) at the pose T, on the ground, with its frame
  ex2(v3, lay, { T, h, r }) {
    const g = scene3(v3, lay, 3.5, "w");
    if (!T) { return; }
    const o = pos(T), x = col(T, 0), y = col(T, 1), z = col(T, 2);
    const n = 24, faces = [[], []];
    for (let k = 0; k < n; k++) {
      const a = 2 * Math.PI * k / n;
      for (let f = 0; f < 2; f++) {
        const c = add(o, z, (f ? 0.5 : -0.5) * h);
        faces[f].push(add(add(c, x, r * Math.cos(a)), y, r * Math.sin(a)));
      }
    }
    for (let k = 0; k < n; k += 3) { line3(v3, g, faces[0][k], faces[1][k], "r1-body"); }
    poly3(v3, g, faces[0], "r1-body", true);
    poly3(v3, g, faces[1], "r1-body", true);
    line3(v3, g, add(o, z, -0.5 * h), add(add(o, z, -0.5 * h), x, r), "r1-mark");
    frame3(v3, g, T, Math.max(0.3, 1.5 * r), "c");
  },
  // Exercise 3: the primary workspace's boundary (generated pieces, their kinds, the link length)
  ex3(view, g, { pieces, kinds, L }) {
    const P = p => `${view.x(p[0]).toFixed(1)} ${view.y(p[1]).toFixed(1)}`;
    let d = "M" + P(pieces[0].start);
    pieces.forEach((p, k) => {
      if (kinds[k] === "arc") {
        const sweep = p.end_angle - p.start_angle, rr = (L * view.s).toFixed(1);
        d += `A${rr} ${rr} 0 ${Math.abs(sweep) > Math.PI ? 1 : 0} ${sweep > 0 ? 0 : 1} ${P(p.end)}`;
      } else {
        d += "L" + P(p.end);
      }
    });
    el("svg:path", { d: d + "Z", class: "r1-workspace" }, g);
  },
  // Exercise 4: the three gears to scale, side by side and meshing, named with their senses
  ex4(lay, radii, W, H) {
    const C = G.consts;
    lay.clear();
    const scale = Math.min((W - 20) / (2 * (radii[0] + radii[1] + radii[2])), (H - 40) / (2 * Math.max(...radii)));
    const cy = H / 2 - 10, centers = [];
    let x = 10;
    radii.forEach((r, k) => {
      x += r * scale;
      centers.push(x);
      el("svg:circle", { cx: x.toFixed(1), cy: cy.toFixed(1), r: (r * scale).toFixed(1), class: "r1-gear r1-gear" + k }, lay.g);
      x += r * scale;
    });
    // the package's names and senses of rotation (relative to the motor's, drawn clockwise), in one row
    // under the gears: each under its gear when there is room, else moved aside (at least LABEL_GAP
    // apart, 60 units in from the edges: a label grown for a phone, keepLegible, is not cut) with a
    // leader line to its gear
    const LABEL_GAP = 125, y = cy + Math.max(...radii) * scale + 18, xs = [];
    centers.forEach((c, k) => { xs.push(Math.max(c, 60, k ? xs[k - 1] + LABEL_GAP : 60)); });
    const over = xs[xs.length - 1] - (W - 60);
    if (over > 0) { for (let k = xs.length - 1; k >= 0; k--) { xs[k] = Math.max(60 + LABEL_GAP * k, xs[k] - over); } }
    radii.forEach((r, k) => {
      const bottom = cy + r * scale;
      if (Math.abs(xs[k] - centers[k]) > 1 || y - bottom > 24) {
        el("svg:line", { x1: centers[k].toFixed(1), y1: bottom.toFixed(1), x2: xs[k].toFixed(1), y2: (y - 12).toFixed(1),
                         class: "r1-leader" }, lay.g);
      }
      el("svg:text", { x: xs[k].toFixed(1), y: y.toFixed(1), class: "r1-label r1-center" }, lay.g,
         C.GEAR_NAMES[k] + (C.GEAR_SENSES[k] > 0 ? " ↻" : " ↺"));
    });
  },
  // Exercise 5: the cylinder of WS1(alpha) (radius), the target and the robot at each of qs
  ex5(v3, lay, state) {
    const g = scene3(v3, lay, 3, "0");
    if (!state) { return; }
    const R = state.radius, circle = z => Array.from({ length: 48 }, (_, k) => [R * Math.cos(k * Math.PI / 24), R * Math.sin(k * Math.PI / 24), z]);
    poly3(v3, g, circle(0), "r1-ws", true);
    poly3(v3, g, circle(5.5), "r1-ws", true);
    for (let k = 0; k < 8; k++) {       // generators of the cylinder of WS1(alpha)
      const a = k * Math.PI / 4;
      line3(v3, g, [R * Math.cos(a), R * Math.sin(a), 0], [R * Math.cos(a), R * Math.sin(a), 5.5], "r1-ws r1-thin");
    }
    line3(v3, g, state.target, [state.target[0], state.target[1], 0], "r1-drop");
    state.qs.slice().reverse().forEach((q, k) => {
      const o = G.rppr_frames(q[0], q[1], q[2], q[3], state.L).map(pos);
      poly3(v3, g, o, k === state.qs.length - 1 ? "r1-link" : "r1-link r1-faded", false);
      o.slice(1, -1).forEach(p => { const s = v3.project(p); el("svg:circle", { cx: s[0].toFixed(1), cy: s[1].toFixed(1), r: "3", class: "r1-joint" }, g); });
    });
    const t = v3.project(state.target);
    el("svg:circle", { cx: t[0].toFixed(1), cy: t[1].toFixed(1), r: "4", class: "r1-target" }, g);
  },
};
// the joint values Exercise 5's figure draws: the solutions, or q1 at four values when it is free
function rpprPoses(ik) {
  return ik.kind === "singular-infinite" ? [0, Math.PI / 2, Math.PI, 3 * Math.PI / 2].map(a => [a, ik.fixed.q2, 0, ik.fixed.q4])
                                         : ik.solutions;
}
// each exercise's figure: its size, its view (3D: [scale, centre]; 2D: the world's window)
const FIGURES = {
  ex1: { w: 340, h: 300, view: [110, [0, 0, 0]] },
  ex2: { w: 420, h: 320, view: [58, [0, 0, 0.4]] },
  ex3: { w: 420, h: 360, window: [-0.5, 4, -0.5, 3.5] },
  ex4: { w: 380, h: 190 },
  ex5: { w: 420, h: 340, view: [44, [0, 0, 2.6]] },
};

// ------------------------------------------------------------------ the widgets
const WIDGETS = {};

// A widget: its controls (from the specs generated for `name`), its list of
// results and its figure (an svg of w x h, with a layer that each update
// redraws; with `view` = [scale, centre], a 3D view of it that the reader
// turns, which calls the body's draw()). `body` draws into them and returns
// its update(), its draw() for a 3D view and, optionally, where the controls
// start (else each in the middle of its range). A control's change calls update().
function defineWidget(name, w, h, label, view, body) {
  WIDGETS[name] = function (root) {
    let update = () => {}, made = null;
    const controls = buildControls(root, name, () => update());
    const res = resultList(root), svg = svgBox(root, w, h, label);   // in this order on the page
    const v3 = view ? view3d(svg, w, h, view[0], view[1], () => made.draw()) : null;
    made = body({ controls: controls, res: res, svg: svg, lay: layer(svg), v3: v3, W: w, H: h });
    update = made.update;
    startAtMiddle(controls, made.start);
    update();
    return { update: update, controls: controls };
  };
}

// Exercise 1: rotation of a convention, and its classified inverse.
defineWidget("ex1", FIGURES.ex1.w, FIGURES.ex1.h, "the fixed frame and the rotated frame", FIGURES.ex1.view, ({ controls, res, v3, lay }) => {
  let last = null;
  function draw() { SCENES.ex1(v3, lay, last ? [[last, "b"]] : []); }
  function update() {
    const v = values(controls);
    const [seq, axes] = v.convention;
    const R = G[`R_${seq}_${axes}`](v.a1, v.a2, v.a3);
    last = R;
    res.set("R", "R", matrixText(R, 4));
    const inv = R1Live.eulerInverse(R, seq, axes);
    res.set("inverse", "inverse", R1Live.eulerDescribe(inv));
    res.set("axis_angle", "axis-angle", R1Live.axisAngleDescribe(R1Live.axisAngle(R)));
    res.set("family", "family (singular)", inv.kind === "singular"
      ? [0, 1].map(t => `t = ${t}: ${vecText(R1Live.eulerFamily(inv, t), 4)}`).join(",  ") : "—");
    draw();
  }
  // a regular start away from the exam's data (ZYZ about moving axes, a few steps off 0)
  const step = G.specs.ex1.a1.step;
  return { update: update, draw: draw,
           start: { convention: String(G.specs.ex1.convention.options.findIndex(o => o[1][0] === "ZYZ" && o[1][1] === "moving")),
                    a1: 6 * step, a2: 9 * step, a3: -4 * step } };
});

// Exercise 2: the pose of the rolling cylinder.
defineWidget("ex2", FIGURES.ex2.w, FIGURES.ex2.h, "the cylinder on the ground plane, with its frame", FIGURES.ex2.view, ({ controls, res, v3, lay }) => {
  let T = null, h = 0, r = 0;
  function draw() { SCENES.ex2(v3, lay, { T, h, r }); }
  function update() {
    const v = values(controls);
    h = v.h; r = v.r;
    T = G.cylinder_pose(v.h, v.r, v.d, v.vartheta, v.varphi);
    res.set("wTc", "wTc", matrixText(T, 4));
    draw();
  }
  return { update: update, draw: draw };
});

// Exercise 3: the PPR robot with its DH frames, and the primary workspace.
defineWidget("ex3", FIGURES.ex3.w, FIGURES.ex3.h, "the PPR robot in the plane (x_w, y_w) and its primary workspace", null, ({ controls, res, svg, lay, W, H }) => {
  const view = view2d(svg, FIGURES.ex3.window, W, H);
  const C = G.consts;
  function P(p) { return `${view.x(p[0]).toFixed(1)} ${view.y(p[1]).toFixed(1)}`; }
  function update() {
    const v = values(controls);
    const q3 = v.q3_deg * Math.PI / 180, L = v.L_;
    const frames = G.ppr_frames(v.q1_, v.q2_, q3, L);
    lay.clear();
    const g = lay.g;
    // workspace: valid when each range is longer than the arc's extent (the package's check)
    const okX = v.q2_max - v.q2_min > C.PPR_MIN_RATIO.x * L, okY = v.q1_max - v.q1_min > C.PPR_MIN_RATIO.y * L;
    if (okX && okY) {
      const ws = G.ppr_workspace(v.q1_min, v.q1_max, v.q2_min, v.q2_max, L);
      SCENES.ex3(view, g, { pieces: ws.pieces, kinds: C.PPR_PIECE_KINDS, L: L });
      res.set("area", "workspace area [m²]", fixed(ws.area, 4));
    } else {
      res.set("area", "workspace area [m²]", "— (needs q_iM − q_im > 2L for each joint)");
    }
    // the robot: joint origins O0..O3 and the gripper at P, frames in the plane
    const o = frames.map(pos);
    el("svg:path", { d: "M" + P(o[0]) + "L" + P(o[1]) + "L" + P(o[2]) + "L" + P(o[3]), class: "r1-link" }, g);
    [1, 2].forEach(k => el("svg:rect", { x: (view.x(o[k][0]) - 5).toFixed(1), y: (view.y(o[k][1]) - 5).toFixed(1),
                                         width: "10", height: "10", class: "r1-joint" }, g));
    el("svg:circle", { cx: view.x(o[2][0]).toFixed(1), cy: view.y(o[2][1]).toFixed(1), r: "4", class: "r1-joint" }, g);
    const Te = frames[4], ze = col(Te, 2), ye = col(Te, 1), pe = pos(Te), jaw = 0.09, depth = 0.12;
    const j1 = add(pe, ye, jaw), j2 = add(pe, ye, -jaw);
    el("svg:path", { d: "M" + P(add(j1, ze, depth)) + "L" + P(j1) + "L" + P(j2) + "L" + P(add(j2, ze, depth)), class: "r1-gripper" }, g);
    frames.slice(0, 4).forEach((T, i) => {
      ["r1-x", "r1-y", "r1-z"].forEach((cls, k) => {
        const a = col(T, k);
        if (Math.abs(a[2]) > 0.5) { return; }            // normal to the sheet: not drawn
        const tip = add(pos(T), a, 0.25);
        el("svg:line", { x1: view.x(pos(T)[0]).toFixed(1), y1: view.y(pos(T)[1]).toFixed(1),
                         x2: view.x(tip[0]).toFixed(1), y2: view.y(tip[1]).toFixed(1), class: "r1-axis " + cls }, g);
      });
      el("svg:text", { x: (view.x(o[i][0]) + 4).toFixed(1), y: (view.y(o[i][1]) + 14).toFixed(1), class: "r1-label" }, g, "RF" + i);
    });
    res.set("p", "P = (p_x, p_y) [m]", vecText([pe[0], pe[1]], 4));
  }
  el("svg:path", { d: `M${view.x(-0.5)} ${view.y(0)}H${view.x(4)}M${view.x(0)} ${view.y(-0.5)}V${view.y(3.5)}`, class: "r1-grid" }, svg, undefined);
  return { update: update };
});

// Exercise 4: the gear train's answers.
defineWidget("ex4", FIGURES.ex4.w, FIGURES.ex4.h, "the three gears, to scale, with their senses of rotation", null, ({ controls, res, lay, W, H }) => {
  const C = G.consts;
  function update() {
    const v = values(controls);
    const J_m = v.J_m_1e4 * 1e-4;        // the notebook's slider is in units of 1e-4 kg m^2
    const a = G.gear_train(v.r_m, v.r_e, v.r_l, J_m, v.tau_m, v.link_resolution);
    const N = G.encoder_pulses(a.counts, C.PULSES_REL_TOL);   // the package's rounding (generated)
    const s = G.gear_speed(v.r_m, v.r_e, v.r_l, v.pulse_rate, N);
    const value = { ...a, ...s, N: N, N_e: G.disc_lines(N, C.QUADRATURE) };
    // every answer of the exercise's specification, labelled as it labels them
    for (const [name, label] of G.answers.ex4) { res.set(label, label, general(value[name], 6)); }
    SCENES.ex4(lay, [v.r_m, v.r_e, v.r_l], W, H);     // the gears to scale
  }
  return { update: update };
});

// Exercise 5: the RPPR robot's classified inverse kinematics.
defineWidget("ex5", FIGURES.ex5.w, FIGURES.ex5.h, "the target, the cylinder of WS1(alpha) and the robot at each solution", FIGURES.ex5.view, ({ controls, res, v3, lay }) => {
  let state = null;
  function draw() { SCENES.ex5(v3, lay, state); }
  function update() {
    const v = values(controls);
    const target = [v.p_x, v.p_y, v.p_z, v.alpha_d];
    const ik = R1Live.rpprInverse(target, v.L_len);
    state = { radius: ik.radius, qs: rpprPoses(ik), L: v.L_len, target: target.slice(0, 3) };
    res.set("kind", "class", ik.kind);
    res.set("summary", "solutions", R1Live.rpprSummary(ik));
    draw();
  }
  // a regular target away from the exam's four (two solutions drawn)
  return { update: update, draw: draw, start: { p_x: 1.5, p_y: -1, p_z: 2, alpha_d: snap(Math.PI / 6, G.specs.ex5.alpha_d) } };
});

// ------------------------------------------------------------------ classified inverses
const R1Live = {
  widgets: {},
  // A figure of `exercise` (an SVG labelled `label`, at the widget's size) drawing its scene from
  // `state`, turnable when 3D: Exercise 1 [[R, name], ...]; 2 {T, h, r}; 3 {pieces, kinds, L}
  // (a window around them); 4 the three radii; 5 {radius, target, L, ik} (the robot at its poses).
  // A 3D figure's state may set its own view, [scale, centre] (else the widget's).
  figure(root, exercise, label, state) {
    const F = FIGURES[exercise], svg = svgBox(root, F.w, F.h, label), lay = layer(svg);
    if (F.view) {
      let v3 = null;
      const [scale, center] = state.view || F.view;
      const draw = () => SCENES[exercise](v3, lay, exercise === "ex5" ? { ...state, qs: rpprPoses(state.ik) } : state);
      v3 = view3d(svg, F.w, F.h, scale, center, draw);
      draw();
    } else if (exercise === "ex3") {
      const pts = state.pieces.map(p => p.start), xs = pts.map(p => p[0]), ys = pts.map(p => p[1]);
      const pad = 0.1 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
      const view = view2d(svg, [Math.min(...xs) - pad, Math.max(...xs) + pad, Math.min(...ys) - pad, Math.max(...ys) + pad], F.w, F.h);
      SCENES.ex3(view, lay.g, state);
    } else {
      SCENES.ex4(lay, state, F.w, F.h);
    }
    return svg;
  },
  formatGeneral: general,              // exposed for tests/test_jsgen.py
  matrixText: matrixText,
  numberText: numberText,              // and for the new-set page (practice.js), with el
  el: el,
  // rppr.inverse_kinematics: the class from the generated margin and the package's tol,
  // the solutions from the generated branch formulas.
  rpprInverse(target, L, tol) {
    tol = tol === undefined ? G.consts.RPPR_TOL : tol;
    const [px, py, pz, alpha] = target;
    const k = G.rppr_classify(px, py, pz, alpha, L);
    const base = { radius: k.radius, margin: k.margin, fixed: {}, solutions: [] };
    // the class by the package's own decision table (rppr.CLASSIFICATION, generated)
    const kind = G.consts.RPPR_CLASSES[G.rppr_class_index(k.margin, k.rho + Math.abs(k.c), tol)];
    if (kind === "none") { return { ...base, kind: kind }; }
    if (kind === "singular-infinite") { return { ...base, kind: kind, fixed: { q2: k.q2, q3: 0, q4: k.q4 } }; }
    if (kind === "singular-single") { return { ...base, kind: kind, solutions: [[k.q1_single, k.q2, 0, k.q4]] }; }
    return { ...base, kind: kind, solutions: [G.rppr_branch_plus(px, py, pz, alpha, L), G.rppr_branch_minus(px, py, pz, alpha, L)] };
  },
  rpprSummary(ik) {                    // RPPRInverse.describe: the package's templates (RPPR_TEXTS)
    const T = G.consts.RPPR_TEXTS, f = q => vecText(q, 4);
    if (ik.kind === "regular") { return fill(T.regular, { plus: f(ik.solutions[0]), minus: f(ik.solutions[1]) }); }
    if (ik.kind === "singular-single") { return fill(T["singular-single"], { q: f(ik.solutions[0]) }); }
    if (ik.kind === "singular-infinite") {
      return fill(T.free, { kind: ik.kind, free: "q1",
                            fixed: Object.entries(ik.fixed).map(([n, x]) => `${n} = ${fixed(x + 0, 4)}`).join(", ") });
    }
    return fill(T.none, { kind: ik.kind });
  },
  // rotations.euler_from_rotation: relabel (i, j, k) to the canonical XYX / XYZ
  // by M = P^T R P, evaluate the generated branch formulas, classify with SINGULAR_TOL.
  eulerInverse(R, sequence, axes, tol) {
    tol = tol === undefined ? G.consts.SINGULAR_TOL : tol;
    // the package's relabelling of the sequence (rotations.euler_relabeling, generated)
    const L = G.consts.EULER_RELABEL[sequence + " " + axes];
    const proper = L.proper, eps = L.eps, perm = L.perm, m = [];
    for (const r of perm) { for (const c of perm) { m.push(R[r][c]); } }
    const f = (proper ? G.euler_proper : G.euler_tait_bryan)(...m);
    const useSum = f.use_sum >= 0;
    let out;
    if (f.sigma > tol) {
      const sols = [f.plus, f.minus].map(([a, b, c]) => {
        if (useSum) { const d = wrap(f.S - (a + c)) / 2; a += d; c += d; }
        else { const d = wrap(f.D - (a - c)) / 2; a += d; c -= d; }
        return [eps * wrap(a), eps * b, eps * wrap(c)];
      });
      if (proper && eps < 0) { sols.reverse(); }
      out = { kind: "regular", sigma: f.sigma, solutions: sols };
    } else {
      const middle = L.middle[useSum ? "sum" : "difference"];
      out = { kind: "singular", sigma: f.sigma, solutions: [], middle: middle,
              fixed: useSum ? "sum" : "difference", value: eps * (useSum ? f.S : f.D) };
    }
    if (L.reverse) {
      out.solutions = out.solutions.map(s => s.slice().reverse());
      if (out.fixed === "difference") { out.value = -out.value; }
    }
    return { ...out, sequence: sequence, axes: axes, tol: tol };
  },
  // rotations.axis_angle_from_rotation: the generated quantities, the package's cases and tol
  axisAngle(R, tol) {
    tol = tol === undefined ? G.consts.SINGULAR_TOL : tol;
    const k = G.axis_angle_parts(...R[0], ...R[1], ...R[2]);
    const unit = r => { const n = Math.hypot(...r); return r.map(x => x / n); };
    if (k.s <= tol && k.c > 0) { return { kind: "singular", case: "theta=0", theta: 0, axis: null, sin_theta: k.s }; }
    let r;
    if (k.c < 0) {
      const d = [k.B[0][0], k.B[1][1], k.B[2][2]], m = d.indexOf(Math.max(...d));
      r = unit([k.B[0][m], k.B[1][m], k.B[2][m]]);   // column m is r_m r, times a positive number
      if (k.s > tol && r[0] * k.v[0] + r[1] * k.v[1] + r[2] * k.v[2] < 0) { r = r.map(x => -x); }
    } else {
      r = unit(k.v.map(x => x / (2 * k.s)));
    }
    if (k.s <= tol) { return { kind: "singular", case: "theta=pi", theta: Math.PI, axis: r, sin_theta: k.s }; }
    return { kind: "regular", case: "regular", theta: k.theta, axis: r, sin_theta: k.s };
  },
  axisAngleDescribe(sol) {             // AxisAngleSolution.describe(decimals=4): its templates
    return fill(G.consts.AXIS_ANGLE_TEXTS[sol.case],
                { theta: fixed(sol.theta, 4), axis: sol.axis ? vecText(sol.axis, 4) : "" });
  },
  eulerFamily(sol, t) {                // EulerSolution.family(t): (t, middle, third)
    return [t, sol.middle, wrap(sol.fixed === "sum" ? sol.value - t : t - sol.value)];
  },
  eulerDescribe(sol) {                 // EulerSolution.describe(decimals=4): its templates
    const f = x => fixed(x + 0, 4), T = G.consts.EULER_TEXTS;
    if (sol.kind === "regular") {
      return fill(T.regular, { sequence: sol.sequence, axes: sol.axes, sigma: f(sol.sigma),
                               solutions: sol.solutions.map(t => vecText(t, 4)).join("  and  ") });
    }
    return fill(T.singular, { sequence: sol.sequence, axes: sol.axes, sigma_e: expo(sol.sigma, 1),
                              tol: general(sol.tol, 6), middle: f(sol.middle), sign: sol.fixed === "sum" ? "+" : "-",
                              value: f(sol.value) });
  },
};
window.R1Live = R1Live;

function start() {
  document.querySelectorAll(".r1-live[data-widget]").forEach(root => {
    const name = root.dataset.widget, make = WIDGETS[name];
    if (!make || !G || !G.specs[name]) { return; }
    root.querySelector(".r1-live-note").remove();
    el("p", { class: "r1-live-title" }, root, "Live in your browser: move a control, the results and the figure follow (computed by JavaScript generated from the book's own sympy formulas).");
    R1Live.widgets[name] = make(root);
    root.classList.add("r1-ready");
  });
}
if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", start); } else { start(); }
})();
