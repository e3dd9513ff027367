// The answers of a practice variant, computed in the browser: R1PRACTICE.solve(variant) gives,
// for data drawn by R1DRAW.draw(seed), the answers robotics1.exam.solve gives (the same JSON
// fields), from the JavaScript generated from the package (R1GEN) and the live widgets'
// classified inverses (R1Live.eulerInverse, R1Live.rpprInverse), and Exercise 3's workspace from
// the Practice page's generated module (R1GEN_PRACTICE: one boundary per q3 range a variant can
// draw, whose shape that range fixes): no formula is typed here.
// tests/test_draw_js.py compares it with the package for hundreds of seeds, in Node.
(function (root) {
"use strict";

// the values of the data's exact strings (robotics1.exam.parse: "7*pi/12", "-sqrt(3)/4", "3/2",
// "0.35", "1, -2, 0"), as the nearest doubles of the forms the variants draw (R1DRAW.parseForm)
function value(text) {
  const f = root.R1DRAW.parseForm(text);
  if (!f) { throw new Error(`value: expected a number, k*pi/n or k*sqrt(m)/n, got "${text}".`); }
  let x = f.coeff === undefined ? 1 : Number(f.coeff);
  if (f.pi) { x *= Math.PI; } else if (f.radicand !== undefined) { x *= Math.sqrt(Number(f.radicand)); }
  if (f.den !== undefined) { x /= Number(f.den); }
  return f.negative ? -x : x;
}
function vector(text) { return String(text).split(",").map(value); }

function matmul(A, B) {
  return A.map((row, i) => B[0].map((_, j) => row.reduce((s, _, k) => s + A[i][k] * B[k][j], 0)));
}
function transpose(A) { return A[0].map((_, j) => A.map(row => row[j])); }
function zero(x) { return x + 0; }     // -0 as 0, as the package's answers give it
function matrix(M) { return M.map(row => row.map(zero)); }

// Exercise 3's workspace for the data d: the generated function of its q3 range (pieces, area),
// the pieces' kinds and the link length
function workspace(d, P) {
  const entry = P.consts.PPR_PRACTICE[`${d.q3_min} ${d.q3_max}`];
  if (!entry) { throw new Error(`ex3: no generated workspace for the range of q3 [${d.q3_min}, ${d.q3_max}].`); }
  const w = P[entry.function](value(d.q1_min), value(d.q1_max), value(d.q2_min), value(d.q2_max), value(d.L));
  return {pieces: w.pieces, area: w.area, kinds: entry.kinds, L: value(d.L)};
}
// Exercise 5's classified inverse of one target (R1Live.rpprInverse), and the target
function rppr(d, target, Live) {
  const t = ["p_x", "p_y", "p_z", "alpha"].map(k => value(target[k]));
  return {ik: Live.rpprInverse(t, value(d.L)), target: t};
}
function solvers(G, Live, P) {
  const C = G.consts;
  return {
    ex1(d) {
      // rotations.rotation_from_axis_angle takes the axis normalised (robotics1.exam.ex1.compute)
      const raw = vector(d.axis), n = Math.hypot(...raw), r = raw.map(c => c / n);
      const R_i = G.R_ZXY_moving(value(d.alpha), value(d.beta), value(d.gamma));
      const R_f = G.R_axis_angle(r[0], r[1], r[2], value(d.theta));
      const R_if = matmul(transpose(R_i), R_f);
      const inv = Live.eulerInverse(R_if, "YXY", "fixed");
      const out = {R_i: matrix(R_i), R_f: matrix(R_f), R_if: matrix(R_if), kind: inv.kind, sigma: zero(inv.sigma),
                   solutions: inv.solutions.map(s => s.map(zero)), axis_unit: r.map(zero)};
      if (inv.kind === "singular") { out.fixed = {chi: zero(inv.middle), [C.EX1_COMBINATION_FIELD[inv.fixed]]: zero(inv.value)}; }
      return out;
    },
    ex2(d) {
      return {wTc: matrix(G.cylinder_pose(value(d.h), value(d.r), value(d.d), value(d.vartheta), value(d.varphi)))};
    },
    ex3(d) {
      const w = workspace(d, P);
      return {vertices: w.pieces.map(p => p.start.map(zero)), area: zero(w.area), pieces: w.kinds.slice()};
    },
    ex4(d) {
      const [r_m, r_e, r_l] = [d.r_m, d.r_e, d.r_l].map(value);
      const a = G.gear_train(r_m, r_e, r_l, value(d.J_m), value(d.tau_m), value(d.link_resolution_deg));
      const N = G.encoder_pulses(a.counts, C.PULSES_REL_TOL);
      const s = G.gear_speed(r_m, r_e, r_l, value(d.pulse_rate), N);
      return {n_me: a.n_me, n_el: a.n_el, n: a.n, J_l: a.J_l, ddtheta_l: a.ddtheta_l, N: N,
              N_e: G.disc_lines(N, C.QUADRATURE), dtheta_m_turns: zero(s.dtheta_m_turns), dtheta_m_rad: zero(s.dtheta_m_rad)};
    },
    ex5(d, target) {
      const {ik} = rppr(d, target, Live);
      const fixed = {};
      for (const [k, x] of Object.entries(ik.fixed)) { fixed[k] = zero(x); }
      return {kind: ik.kind, solutions: ik.solutions.map(q => q.map(zero)), fixed: fixed, margin: zero(ik.margin)};
    },
  };
}

// every exercise's answers; Exercise 5's, one per target
function solve(variant, G, Live, P) {
  const S = solvers(G || root.R1GEN, Live || root.R1Live, P || root.R1GEN_PRACTICE), d = variant.data;
  return {ex1: S.ex1(d.ex1), ex2: S.ex2(d.ex2), ex3: S.ex3(d.ex3), ex4: S.ex4(d.ex4),
          ex5: d.ex5.targets.map(t => S.ex5(d.ex5, t))};
}

// ---------------------------------------------------------------- the answers as `./run solve` prints them
// robotics1.exam.text.format_text (its order: the specification's answers, then the fixed values);
// not the package's diagnostics of Exercise 5, its `margin` (on the singular cylinder, rounding
// noise whose digits differ between the exact and the browser's route) and its `reason` sentence
const numberText = (x, d) => root.R1Live.numberText(x, d);   // robotics1.printing.number_text
function rowsText(M, d) {              // robotics1.printing.matrix_rows_text
  const texts = M.map(row => row.map(x => numberText(x, d)));
  const width = Math.max(...texts.flat().map(t => t.length));
  return texts.map(row => "  [" + row.map(t => t.padStart(width)).join("  ") + "]").join("\n");
}
// an answer that the package computes exactly as an integer (robotics1.exam.spec.finite_number)
// comes here as a double at most a few roundings away from it
function whole(x) { return Number.isInteger(x) || Math.abs(x - Math.round(x)) <= 1e-12 * Math.abs(x); }
function formatText(ex, answers, d, G) {
  G = G || root.R1GEN;
  const keys = G.answers[ex].map(([name]) => name).concat(["fixed"].filter(k => k in answers && !G.answers[ex].some(([n]) => n === k)));
  const lines = [];
  for (const key of keys) {
    const v = answers[key];
    if (["R_i", "R_f", "R_if", "wTc"].includes(key)) {
      lines.push(`${key} =\n${rowsText(v, d)}`);
    } else if (key === "solutions") {
      const names = ex === "ex1" ? "(phi, chi, psi) [rad]" : "q = (q1, q2, q3, q4) [rad, m, m, rad]";
      let body = v.map(s => "  (" + s.map(x => numberText(x, d)).join(", ") + ")").join("\n");
      if (!body) {
        body = {"singular": "  infinitely many: only the fixed values below are determined",
                "singular-infinite": "  infinitely many: q1 is free, the fixed values below"}[answers.kind] || "  none";
      }
      lines.push(`solutions ${names}:\n${body}`);
    } else if (key === "vertices") {
      lines.push("vertices (x_w, y_w), counter-clockwise:\n"
                 + v.map(([x, y], k) => `  P${k + 1} = (${numberText(x, d)}, ${numberText(y, d)})`).join("\n"));
    } else if (key === "pieces") {
      lines.push("pieces = " + v.map((p, k) => `P${k + 1}-P${(k + 1) % v.length + 1} ${p}`).join(", "));
    } else if (key === "fixed") {
      lines.push("fixed: " + (Object.entries(v).map(([k, x]) => `${k} = ${numberText(x, d)}`).join(", ") || "-"));
    } else if (typeof v === "number" && ex === "ex4" && whole(v) && (key !== "dtheta_m_rad" || v === 0)) {
      // Exercise 4 is solved exactly: an integer result prints as one (2 pi times a rational is
      // an integer only when 0)
      lines.push(`${key} = ${Math.round(v)}`);
    } else if (typeof v === "number") {
      const a = Math.abs(v);
      lines.push(a >= 1e5 || (a > 0 && a < 10 ** -d) ? `${key} = ${root.R1Live.formatGeneral(v, d)}` : `${key} = ${numberText(v, d)}`);
    } else {
      lines.push(`${key} = ${v}`);
    }
  }
  return lines.join("\n");
}

// ---------------------------------------------------------------- the page: book/practice/new
// A statement (Markdown with $math$, robotics1.exam.spec.Exercise.statement_of) as HTML: the text escaped, each
// formula in a span that the book's MathJax typesets (its processHtmlClass: "math")
function escapeHtml(t) { return t.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;"); }
function statementHtml(text) {
  return text.split("$").map((part, k) => k % 2
    ? `<span class="math notranslate nohighlight">\\(${escapeHtml(part)}\\)</span>` : escapeHtml(part)).join("");
}
const el = (tag, attrs, parent, text) => root.R1Live.el(tag, attrs, parent, text);
function randomSeed() {                // a short seed, easy to note down and share
  const u = new Uint32Array(1);
  (root.crypto || globalThis.crypto).getRandomValues(u);
  return u[0] % 1000000;
}
function seedOf(text) {                // a seed typed or in the address, checked as the generator checks it
  if (!/^\s*\d+\s*$/.test(text)) { throw new RangeError(`seed: expected an integer 0 <= seed < 2**53, got "${text}".`); }
  const seed = Number(text);
  new root.R1DRAW.Rng(seed);           // the generator's own check (RangeError naming the limit)
  return seed;
}
// Exercise 2's figure: the cylinder at the pose T, viewed at its size (with the world's origin too
// when `withOrigin`: the widget's view is for its sliders' ranges, 3 m)
function cylinder(T, d2, withOrigin) {
  const h = value(d2.h), r = value(d2.r), p = [T[0][3], T[1][3], T[2][3]];
  const reach = withOrigin ? Math.hypot(p[0], p[1]) : 0;
  const center = withOrigin ? [p[0] / 2, p[1] / 2, r] : p;
  return {T: T, h: h, r: r, view: [120 / Math.max(h, 2 * r, 0.3, reach), center]};
}
// a figure of the set (the live widgets' scene, R1Live.figure), captioned as the book's figures
// are: "Fig. E<N>.<k> — what it shows", numbered in each exercise in the order they appear
const figureCount = {};
function figure(parent, exercise, caption, state) {
  const f = el("figure", {class: "r1-newset-figure"}, parent);
  root.R1Live.figure(f, exercise, caption, state);
  figureCount[exercise] = (figureCount[exercise] || 0) + 1;
  const cap = el("figcaption", {}, f);
  el("span", {class: "caption-text"}, cap, `Fig. E${exercise.slice(2)}.${figureCount[exercise]} — ${caption}.`);
  return f;
}
function startNewSet() {
  const top = document.querySelector(".r1-newset");
  if (!top || !root.R1DRAW || !root.R1GEN || !root.R1GEN_PRACTICE) { return; }
  const places = {};
  document.querySelectorAll(".r1-newset-exercise[data-exercise]").forEach(p => { places[p.dataset.exercise] = p; });
  top.textContent = "";
  const form = el("form", {class: "r1-newset-form", autocomplete: "off"}, top);
  el("label", {for: "r1-newset-seed"}, form, "Seed");
  const input = el("input", {id: "r1-newset-seed", type: "text", inputmode: "numeric", size: "17", spellcheck: "false"}, form);
  el("button", {type: "submit", class: "r1-newset-draw"}, form, "Draw this set");
  const fresh = el("button", {type: "button", class: "r1-newset-new"}, form, "New data");
  const status = el("p", {class: "r1-newset-status", "aria-live": "polite"}, top);

  function show(seed) {
    const variant = root.R1DRAW.draw(seed), texts = root.R1DRAW.statements(variant);
    const answers = solve(variant);
    input.value = String(seed);
    const url = new URL(window.location.href);
    url.searchParams.set("seed", String(seed));
    window.history.replaceState(null, "", url.toString());
    status.textContent = `The set of seed ${seed}: the same data as ./run variant --seed ${seed}.`;
    const all = Object.values(places);
    if (root.MathJax && root.MathJax.typesetClear) { root.MathJax.typesetClear(all); }
    const d = variant.data;
    for (const ex in figureCount) { delete figureCount[ex]; }
    for (const [ex, place] of Object.entries(places)) {
      place.textContent = "";
      const p = el("p", {class: "r1-newset-statement", "data-tex": texts[ex]}, place);
      p.innerHTML = statementHtml(texts[ex]);
      if (ex === "ex2") {
        figure(place, "ex2", "The cylinder at rest, with its frame RF_c, on the plane (x_w, y_w)",
               cylinder(root.R1GEN.cylinder_pose(value(d.ex2.h), value(d.ex2.r), 0, 0, 0), d.ex2, false));
      } else if (ex === "ex4") {
        figure(place, "ex4", "The three gears to scale (radii r_m, r_e, r_l), with their senses of rotation",
               [d.ex4.r_m, d.ex4.r_e, d.ex4.r_l].map(value));
      }
      const details = el("details", {class: "r1-newset-answers"}, place);
      el("summary", {}, details, "Answers");
      // written when opened: no answer is in the page before the reader asks for it
      details.addEventListener("toggle", () => {
        if (!details.open || details.querySelector(".r1-newset-answer")) { return; }
        if (ex === "ex5") {
          answers.ex5.forEach((a, k) => {
            el("p", {class: "r1-newset-target"}, details, `Target ${k + 1}:`);
            el("pre", {class: "r1-newset-answer"}, details, formatText(ex, a, 4));
            const {ik, target} = rppr(d.ex5, d.ex5.targets[k], root.R1Live);
            const shows = {"regular": "and the robot at both solutions (the second faded)",
                           "singular-single": "and the robot at its one solution, on the cylinder",
                           "singular-infinite": "and the robot at four values of the free q1",
                           "none": "which the target is inside: no solution reaches it"}[a.kind];
            figure(details, "ex5", `Target ${k + 1} (the black dot), the cylinder of WS1(alpha) ${shows}`,
                   {radius: ik.radius, target: target.slice(0, 3), L: value(d.ex5.L), ik: ik});
          });
          return;
        }
        el("pre", {class: "r1-newset-answer"}, details, formatText(ex, answers[ex], 4));
        if (ex === "ex1") {
          figure(details, "ex1", "RF_i and RF_f in the world frame (grey)", [[answers.ex1.R_i, "i"], [answers.ex1.R_f, "f"]]);
        } else if (ex === "ex2") {
          figure(details, "ex2", "The cylinder at the end, with its frame RF_c, and the world frame",
                 cylinder(answers.ex2.wTc, d.ex2, true));
        } else if (ex === "ex3") {
          figure(details, "ex3", "The primary workspace in the plane (x_w, y_w)", workspace(d.ex3, root.R1GEN_PRACTICE));
        }
      });
    }
    if (root.MathJax && root.MathJax.startup && root.MathJax.startup.promise && root.MathJax.typesetPromise) {
      root.MathJax.startup.promise.then(() => root.MathJax.typesetPromise(all));
    }
  }
  form.addEventListener("submit", (event) => {
    event.preventDefault();
    try {
      show(seedOf(input.value));
    } catch (err) {
      status.textContent = String(err.message || err);
    }
  });
  fresh.addEventListener("click", () => show(randomSeed()));
  const asked = new URL(window.location.href).searchParams.get("seed");
  let seed = null, problem = null;
  if (asked !== null) {
    try { seed = seedOf(asked); } catch (err) { problem = String(err.message || err); }
  }
  show(seed === null ? randomSeed() : seed);
  if (problem) { status.textContent = `${problem} A new set was drawn instead.`; }
}

const R1PRACTICE = {value, vector, solve, formatText, statementHtml, start: startNewSet};
root.R1PRACTICE = R1PRACTICE;
if (typeof module !== "undefined") { module.exports = R1PRACTICE; }
if (typeof document !== "undefined" && document.querySelector) {
  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", startNewSet); } else { startNewSet(); }
}
})(typeof window !== "undefined" ? window : globalThis);
