// The answers of a practice variant, computed in the browser: R1PRACTICE.solve(variant) gives,
// for data drawn by R1DRAW.draw(seed), the answers robotics1.exam.solve gives (the same JSON
// fields), from the JavaScript generated from the package (R1GEN) and the live widgets'
// classified inverses (R1Live.eulerInverse, R1Live.rpprInverse): no formula is typed here.
// Exercise 3's workspace is not computed here yet: the generated boundary is the one of the
// exam's q3 range (the live widget's), and a variant draws others.
// tests/test_draw_js.py compares it with the package for hundreds of seeds, in Node.
(function (root) {
"use strict";

// the values of the data's exact strings (robotics1.exam.parse: "7*pi/12", "-sqrt(3)/4", "3/2",
// "0.35", "1, -2, 0"), as the nearest doubles of the forms the variants draw
const FORM = /^(-?)(?:(\d+(?:\.\d+)?)\*?)?(pi|sqrt\((\d+)\))?(?:\/(\d+))?$/;
function value(text) {
  const m = FORM.exec(String(text).replace(/\s+/g, ""));
  if (!m || (m[2] === undefined && m[3] === undefined)) { throw new Error(`value: expected a number, k*pi/n or k*sqrt(m)/n, got "${text}".`); }
  const [, sign, coeff, unit, radicand, den] = m;
  let x = coeff === undefined ? 1 : Number(coeff);
  if (unit === "pi") { x *= Math.PI; } else if (unit !== undefined) { x *= Math.sqrt(Number(radicand)); }
  if (den !== undefined) { x /= Number(den); }
  return sign ? -x : x;
}
function vector(text) { return String(text).split(",").map(value); }

function matmul(A, B) {
  return A.map((row, i) => B[0].map((_, j) => row.reduce((s, _, k) => s + A[i][k] * B[k][j], 0)));
}
function transpose(A) { return A[0].map((_, j) => A.map(row => row[j])); }
function zero(x) { return x + 0; }     // -0 as 0, as the package's answers give it
function matrix(M) { return M.map(row => row.map(zero)); }

function solvers(G, Live) {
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
    ex4(d) {
      const [r_m, r_e, r_l] = [d.r_m, d.r_e, d.r_l].map(value);
      const a = G.gear_train(r_m, r_e, r_l, value(d.J_m), value(d.tau_m), value(d.link_resolution_deg));
      const N = G.encoder_pulses(a.counts, C.PULSES_REL_TOL);
      const s = G.gear_speed(r_m, r_e, r_l, value(d.pulse_rate), N);
      return {n_me: a.n_me, n_el: a.n_el, n: a.n, J_l: a.J_l, ddtheta_l: a.ddtheta_l, N: N,
              N_e: G.disc_lines(N, C.QUADRATURE), dtheta_m_turns: zero(s.dtheta_m_turns), dtheta_m_rad: zero(s.dtheta_m_rad)};
    },
    ex5(d, target) {
      const ik = Live.rpprInverse(["p_x", "p_y", "p_z", "alpha"].map(k => value(target[k])), value(d.L));
      const fixed = {};
      for (const [k, x] of Object.entries(ik.fixed)) { fixed[k] = zero(x); }
      return {kind: ik.kind, solutions: ik.solutions.map(q => q.map(zero)), fixed: fixed, margin: zero(ik.margin)};
    },
  };
}

// every exercise's answers but Exercise 3's; Exercise 5's, one per target
function solve(variant, G, Live) {
  const S = solvers(G || root.R1GEN, Live || root.R1Live), d = variant.data;
  return {ex1: S.ex1(d.ex1), ex2: S.ex2(d.ex2), ex4: S.ex4(d.ex4),
          ex5: d.ex5.targets.map(t => S.ex5(d.ex5, t))};
}

// ---------------------------------------------------------------- the answers as `./run solve` prints them
// robotics1.exam.text.format_text (its order: the specification's answers, then the fixed values);
// not the package's diagnostics of Exercise 5, its `margin` (on the singular cylinder, rounding
// noise whose digits differ between the exact and the browser's route) and its `reason` sentence
function numberText(x, d) {            // robotics1.printing.number_text: -0.0000 as 0.0000
  const t = x.toFixed(d);
  return /^-0\.?0*$/.test(t) ? t.slice(1) : t;
}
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

const R1PRACTICE = {value, vector, solve, formatText};
root.R1PRACTICE = R1PRACTICE;
if (typeof module !== "undefined") { module.exports = R1PRACTICE; }
})(typeof window !== "undefined" ? window : globalThis);
