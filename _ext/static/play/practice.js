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

// ---------------------------------------------------------------- answer keys
// R1PRACTICE.key(ex, d, answers) is the answer key robotics1.exam.grading.answer_key(ex, d) gives
// (AnswerKey.to_json: the JSON the Practice pages' check-answer.js reads), built here for a set drawn
// in the page: the groups' layout, the hints, verdict words and tolerances are the package's tables
// (R1GEN_PRACTICE.consts.GRADING, robotics1.jsgen.grading_tables); the values are the answers of
// R1PRACTICE.solve and the generated functions (R1GEN) evaluated at the mistakes' data. This
// section holds only which near misses each exercise's `grading` lists, in its order
// (robotics1.exam.ex1 ... ex5 .grading); tests/test_draw_js.py compares the keys of 200 sets.
function cond(key, v, angle, tol, period) {     // grading.value_box / equal: the box `key` holds v
  const c = {terms: [[key, 1.0]], value: v};
  if (angle) { c.angle = true; }
  if (tol !== undefined) { c.tol = tol; }
  if (period !== undefined) { c.period = period; }
  return c;
}
const equal = (keys, values, angle, tol) => keys.map((k, i) => cond(k, values[i], angle, tol));
const wordIs = (key, text) => ({terms: [[key, 1.0]], value: String(text).toLowerCase()});
const combination = (coefs, v, angle) => {
  const c = {terms: Object.entries(coefs).map(([k, x]) => [k, x]), value: v};
  if (angle) { c.angle = true; }
  return c;
};
function matrixConditions(prefix, M) {  // grading.matrix_conditions, 3 x 3
  const out = [];
  for (let i = 0; i < 3; i++) { for (let j = 0; j < 3; j++) { out.push(cond(`${prefix}_${i + 1}${j + 1}`, M[i][j])); } }
  return out;
}
function degreeMisses(right, keys, K) {   // grading.degree_misses
  const out = [];
  for (const alt of right) {
    const conds = alt.filter(c => c.terms.length === 1 && keys.includes(c.terms[0][0]) && typeof c.value === "number"
                                  && c.angle && Math.abs(c.value) > K.DEGREE_MIN)
                     .map(c => cond(c.terms[0][0], c.value / (Math.PI / 180), false, K.DEGREE_TOL, K.DEGREE_PERIOD));
    if (conds.length) { out.push({hint: K.DEGREE_HINT, conditions: conds}); }
  }
  return out;
}
// decimals that give about `significant` digits (robotics1.exam.text.decimals_for)
function decimalsFor(x, significant) {
  if (x === 0) { return 4; }
  return Math.min(6, Math.max(0, significant - 1 - Math.floor(Math.log10(Math.abs(x)))));
}
const miss = (hint, conditions) => ({hint: hint, conditions: conditions});

function keyMakers(G, Live, K) {
  const H = K.HINTS;
  return {
    ex1(d, a) {
      const R_i = a.R_i, R_f = a.R_f, R_if = a.R_if, h = H.ex1;
      const R_i_fixed = G.R_ZXY_fixed(value(d.alpha), value(d.beta), value(d.gamma));
      const wrongR = [transpose(R_if), matmul(R_f, transpose(R_i)), matmul(R_i, R_f), matmul(transpose(R_i_fixed), R_f)]
        .map((M, k) => [M, h[K.EX1_WRONG_R[k]]]);
      const mat = {right: [matrixConditions("R_if", R_if)], misses: wrongR.map(([M, hint]) => miss(hint, matrixConditions("R_if", M)))};
      const sigma = {right: [[cond("sigma", a.sigma)]], misses: [miss(h.sigma_sign, [cond("sigma", -a.sigma)])]};
      const rows = ["1", "2"], triple = ["phi", "chi", "psi"], names = k => triple.map(n => n + k);
      const rowsHold = angles => rows.flatMap((k, i) => equal(names(k), angles[i], true));
      let right, misses = [];
      if (a.kind === "regular") {
        const [plus, minus] = a.solutions;
        right = [rowsHold([plus, minus]), rowsHold([minus, plus])];
        misses.push(miss(h.same_solution, rowsHold([plus, plus])), miss(h.same_solution, rowsHold([minus, minus])));
        for (const k of rows) {
          for (const [s, t] of [[plus, minus], [minus, plus]]) {
            for (const mix of [[t[0], s[1], s[2]], [s[0], s[1], t[2]], [t[0], s[1], t[2]]]) {
              misses.push(miss(h.mixed, equal(names(k), mix, true)));
            }
          }
          misses.push(miss(h.atan2_order, [cond(`chi${k}`, Math.atan2(R_if[1][1], a.sigma), true)]));
        }
        for (const [M, hint] of wrongR) {
          const inv = Live.eulerInverse(M, "YXY", "fixed");
          if (inv.kind !== "regular") { continue; }
          for (const t of inv.solutions) {
            for (const k of rows) { misses.push(miss(fill(h.other_matrix, {hint: hint}), equal(names(k), t, true))); }
          }
        }
        misses = misses.concat(degreeMisses(right, rows.flatMap(names), K));
      } else {
        // the singular case's fixed values, as R1PRACTICE.solve gives them: chi and the fixed combination
        const comb = Object.keys(a.fixed).find(k => k !== "chi"), chi = a.fixed.chi, fixedValue = a.fixed[comb];
        const plusSum = comb === G.consts.EX1_COMBINATION_FIELD.sum, sign = plusSum ? 1 : -1;
        const family = k => [cond(`chi${k}`, chi, true), combination({[`phi${k}`]: 1, [`psi${k}`]: sign}, fixedValue, true)];
        const free = k => [cond(`chi${k}`, chi, true), wordIs(`phi${k}`, "free"), cond(`psi${k}`, fixedValue, true)];
        right = [];
        for (const r1 of [family("1"), free("1")]) { for (const r2 of [family("2"), free("2")]) { right.push(r1.concat(r2)); } }
        const [fixed, other] = plusSum ? ["\\phi + \\psi", "\\phi - \\psi"] : ["\\phi - \\psi", "\\phi + \\psi"];
        const hint = fill(h.combination, {chi: numberText(chi, 4), fixed: fixed, other: other});
        for (const k of rows) {
          misses.push(miss(hint, [cond(`chi${k}`, chi, true), combination({[`phi${k}`]: 1, [`psi${k}`]: -sign}, fixedValue, true)]));
        }
      }
      return {R_if: mat, sigma: sigma, angles: {right: right, misses: misses}};
    },
    ex2(d, a) {
      const [hh, r, dist, th, ph] = ["h", "r", "d", "vartheta", "varphi"].map(k => value(d[k])), T = a.wTc, h = H.ex2;
      const wrong = [[G.cylinder_pose(hh, r, dist, th, ph + 2 * dist / r), h.roll_sign],
                     [G.cylinder_pose(hh, r, dist, th, ph + dist / r), h.no_roll],
                     [G.cylinder_pose(hh, r, dist, th + ph, 0.0), h.varphi_fixed],
                     [G.cylinder_pose(hh, r, dist, 0.0, th + ph), h.vartheta_current]];
      const R = {right: [matrixConditions("R", T)],
                 misses: wrong.concat([[transpose(T.slice(0, 3).map(row => row.slice(0, 3))), h.transposed]])
                              .map(([M, hint]) => miss(hint, matrixConditions("R", M)))};
      const keys = ["p_x", "p_y", "p_z"], pos = M => [0, 1, 2].map(i => M[i][3]);
      const pWrong = wrong.map(([M, hint]) => [pos(M), hint]);
      pWrong.push([[hh / 2, dist, r], h.centre]);
      return {R: R, p: {right: [equal(keys, pos(T))], misses: pWrong.map(([v, hint]) => miss(hint, equal(keys, v)))}};
    },
    ex3(d, a) {
      const [q1m, q1M, q2m, q2M] = ["q1_min", "q1_max", "q2_min", "q2_max"].map(k => value(d[k])), h = H.ex3;
      const one = (k, v, misses) => ({right: [[cond(k, v)]], misses: misses.map(([m, hint]) => miss(hint, [cond(k, m)]))});
      return {area: one("area", a.area, [[(q1M - q1m) * (q2M - q2m), h.rectangle]]),
              xmax: one("xmax", Math.max(...a.vertices.map(v => v[0])), [[q2M, h.x_link]]),
              ymin: one("ymin", Math.min(...a.vertices.map(v => v[1])), [[q1m, h.y_link]])};
    },
    ex4(d, a) {
      const [J_m, tau, res] = ["J_m", "tau_m", "link_resolution_deg"].map(k => value(d[k])), h = H.ex4;
      const n = a.n, n_el = a.n_el, n_me = a.n_me, up = x => Math.ceil(x - K.COUNT_SLACK), S = K.EX4_SIGNIFICANT;
      const rows = {
        J_l: [a.J_l, decimalsFor(a.J_l, S.J_l), [[J_m * n, h.J_l_n], [J_m / n ** 2, h.J_l_divided], [J_m * n_me ** 2, h.J_l_n_me]]],
        ddtheta_l: [a.ddtheta_l, decimalsFor(a.ddtheta_l, S.ddtheta_l), [[tau / (n * J_m), h.acc_link_inertia],
                    [tau * n / (2 * J_m), h.acc_times_n], [tau / (2 * J_m), h.acc_motor]]],
        N: [a.N, 0, [[up(360 / res), h.N_link], [up(360 * n_el / res), h.N_inverse], [a.N - 1, h.N_round]]],
        N_e: [a.N_e, 0, [[a.N, h.N_e_quadrature], [a.N_e - 1, h.N_e_round]]],
        dtheta_m_rad: [a.dtheta_m_rad, decimalsFor(a.dtheta_m_rad, S.dtheta_m_rad), [[-a.dtheta_m_rad, h.speed_sign],
                       [a.dtheta_m_turns, h.speed_turns]]],
      };
      const out = {};
      for (const [k, [v, decimals, misses]] of Object.entries(rows)) {
        out[k] = {right: [[cond(k, v)]], decimals: {[k]: decimals},
                  misses: misses.map(([m, hint]) => miss(hint, [cond(k, m)]))};
      }
      return out;
    },
    ex5(d, answers) {
      const L = value(d.L), out = {};
      answers.forEach((ak, i) => {
        const k = i + 1, t = d.targets[i], kind = ak.kind;
        out[`kind${k}`] = {right: [[wordIs(`kind${k}`, kind)]],
                           misses: K.KINDS.filter(o => o !== kind).map(o => miss(K.KIND_HINTS[kind], [wordIs(`kind${k}`, o)]))};
        const keys = [1, 2, 3, 4].map(j => `q${j}${k}`);
        const ang = q => equal(keys.slice(0, 1), q.slice(0, 1), true).concat(equal(keys.slice(1, 3), q.slice(1, 3)),
                                                                                equal(keys.slice(3), q.slice(3), true));
        let right, misses = [];
        if (kind === "regular" || kind === "singular-single") {
          right = ak.solutions.map(ang);
          misses.push(miss(H.ex5.q2_sign, equal(keys.slice(1, 2), [value(t.p_z) + L * Math.sin(value(t.alpha))])));
          if (kind === "regular") {
            const [[p1, , p3], [m1, , m3]] = ak.solutions;
            misses.push(miss(H.ex5.mixed, equal(keys.slice(0, 1), [p1], true).concat(equal(keys.slice(2, 3), [m3]))),
                        miss(H.ex5.mixed, equal(keys.slice(0, 1), [m1], true).concat(equal(keys.slice(2, 3), [p3]))));
          }
          misses = misses.concat(degreeMisses(right, [keys[0], keys[3]], K));
        } else if (kind === "singular-infinite") {
          const f = ak.fixed;
          right = [[wordIs(keys[0], "free")].concat(equal(keys.slice(1, 3), [f.q2, f.q3]), equal(keys.slice(3), [f.q4], true))];
        } else {
          right = [keys.map(q => wordIs(q, "none"))];
        }
        for (const w of ["free", "none"]) {
          if (!right[0].some(c => c.value === w)) { misses.push(miss(K.KIND_HINTS[kind], [wordIs(keys[0], w)])); }
        }
        out[`q${k}`] = {right: right, misses: misses};
      });
      return out;
    },
  };
}
// the key of exercise `ex` for its data `d` and answers (R1PRACTICE.solve's; Exercise 5: one per target)
function key(ex, d, answers, G, Live, P) {
  G = G || root.R1GEN; Live = Live || root.R1Live; P = P || root.R1GEN_PRACTICE;
  const K = P.consts.GRADING, made = keyMakers(G, Live, K)[ex](d, answers);
  const groups = [];
  for (const layout of K.LAYOUTS[ex]) {
    const g = made[layout.name];
    if (!g) { continue; }                 // Exercise 5: the exam's fourth target, beyond this set's
    const boxes = layout.boxes.map(b => {
      const decimals = g.decimals && g.decimals[b.key] !== undefined ? g.decimals[b.key] : b.decimals;
      return {...b, decimals: decimals, asked: decimals === null ? "" : K.ASKED[String(decimals)]};
    });
    const tols = {}, answer = {};
    for (const b of boxes) { tols[b.key] = b.decimals === null ? 0.0 : K.TOLS[String(b.decimals)]; }
    for (const c of g.right[0]) { if (c.terms.length === 1) { answer[c.terms[0][0]] = c.value; } }
    // without the near misses that the answer itself meets (robotics1.exam.grading.key_of)
    const misses = g.misses.filter(m => !root.R1CHECK.allHold(m.conditions, tols, answer));
    groups.push({name: layout.name, title: layout.title, symbol: layout.symbol, boxes: boxes, tols: tols,
                 right: g.right, misses: misses});
  }
  return {exercise: ex, marks: K.MARKS, groups: groups};
}
function fill(template, fields) { return root.R1DRAW.fill(template, fields); }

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
function formatText(ex, answers, d, G, only) {
  G = G || root.R1GEN;
  const keys = G.answers[ex].map(([name]) => name).concat(["fixed"].filter(k => k in answers && !G.answers[ex].some(([n]) => n === k)))
    .filter(k => !only || only.includes(k));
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
const statementHtml = text => root.R1CHECK.mathHtml(text);   // check-answer.js's, as the boxes' labels
const el = (tag, attrs, parent, text) => root.R1Live.el(tag, attrs, parent, text);
// math written after the page's first typesetting (a figure's caption, a step): typeset by the page's MathJax
function typeset(node) {
  const M = root.MathJax;
  if (M && M.startup && M.startup.promise && M.typesetPromise) {
    M.startup.promise.then(() => M.typesetPromise([node])).catch(() => {});
  }
}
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
  root.R1Live.figure(f, exercise, caption.replace(/\$/g, "").replace(/\\/g, ""), state);   // its SVG's label: the TeX as text
  figureCount[exercise] = (figureCount[exercise] || 0) + 1;
  const text = `Fig. E${exercise.slice(2)}.${figureCount[exercise]} — ${caption}.`;
  const cap = el("figcaption", {"data-tex": text}, f);
  el("span", {class: "caption-text"}, cap).innerHTML = statementHtml(text);
  typeset(cap);
  return f;
}
// The solution of an exercise as steps: each answer in the specification's order (what it is, and
// its value as `./run solve` prints it), Exercise 5's target by target; the figures with the last
// step that they show. Each figure is a function of the step's element.
function solutionSteps(ex, answers, d) {
  if (ex === "ex5") {
    return answers.ex5.map((a, k) => ({title: `target ${k + 1}, its case and every solution`, text: formatText(ex, a, 4),
      figures: [box => {
        const {ik, target} = rppr(d.ex5, d.ex5.targets[k], root.R1Live);
        const shows = {"regular": "and the robot at both solutions (the second faded)",
                       "singular-single": "and the robot at its one solution, on the cylinder",
                       "singular-infinite": "and the robot at four values of the free $q_1$",
                       "none": "which the target is inside: no solution reaches it"}[a.kind];
        figure(box, "ex5", `Target ${k + 1} (the black dot), the cylinder of $WS_1(\\alpha)$ ${shows}`,
               {radius: ik.radius, target: target.slice(0, 3), L: value(d.ex5.L), ik: ik});
      }]}));
  }
  const a = answers[ex], figs = {
    R_f: [box => figure(box, "ex1", "$RF_i$ and $RF_f$ in the world frame (grey)", [[a.R_i, "i"], [a.R_f, "f"]])],
    wTc: [box => figure(box, "ex2", "The cylinder at the end, with its frame $RF_c$, and the world frame", cylinder(a.wTc, d.ex2, true))],
    vertices: [box => figure(box, "ex3", "The primary workspace in the plane $(x_w, y_w)$", workspace(d.ex3, root.R1GEN_PRACTICE))],
  };
  return root.R1GEN.answers[ex].map(([name, , what]) => ({
    title: what, text: formatText(ex, a, 4, undefined, name === "solutions" ? ["solutions", "fixed"] : [name]),
    figures: ex === "ex2" || ex === "ex3" || name === "R_f" ? figs[name] : []}));
}
function startNewSet() {
  const top = document.querySelector(".r1-newset");
  if (!top || !root.R1DRAW || !root.R1GEN || !root.R1GEN_PRACTICE || !root.R1CHECK) { return; }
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
        figure(place, "ex2", "The cylinder at rest, with its frame $RF_c$, on the plane $(x_w, y_w)$",
               cylinder(root.R1GEN.cylinder_pose(value(d.ex2.h), value(d.ex2.r), 0, 0, 0), d.ex2, false));
      } else if (ex === "ex4") {
        figure(place, "ex4", "The three gears to scale (radii $r_m$, $r_e$, $r_l$), with their senses of rotation",
               [d.ex4.r_m, d.ex4.r_e, d.ex4.r_l].map(value));
      }
      // the answer boxes, checked in the page against the set's key (R1PRACTICE.key, as the
      // package builds it): every correct alternative accepted, a near miss told its step
      const boxes = el("form", {class: "check-answer", "data-exercise": `n-${ex}`, autocomplete: "off"}, place);
      root.R1CHECK.attach(boxes, key(ex, d[ex], answers[ex]));
      const details = el("details", {class: "r1-newset-answers"}, place);
      el("summary", {}, details, "Solution, one step at a time");
      // written when opened, a step at a time: no answer is in the page before the reader asks for it
      details.addEventListener("toggle", () => {
        if (!details.open || details.querySelector(".r1-newset-step")) { return; }
        const steps = solutionSteps(ex, answers, d);
        const next = el("button", {type: "button", class: "r1-newset-next"}, details);
        let shown = 0;
        const step = () => {
          const s = steps[shown++], box = el("div", {class: "r1-newset-step"});
          details.insertBefore(box, next);
          el("p", {class: "r1-newset-step-title"}, box, `Step ${shown} of ${steps.length}: ${s.title}`);
          el("pre", {class: "r1-newset-answer"}, box, s.text);
          (s.figures || []).forEach(f => f(box));
          if (shown === steps.length) { next.remove(); } else { next.textContent = `Next step (${shown + 1} of ${steps.length})`; }
        };
        next.addEventListener("click", () => { step(); next.focus(); });
        step();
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

const R1PRACTICE = {value, vector, solve, key, formatText, statementHtml, start: startNewSet};
root.R1PRACTICE = R1PRACTICE;
if (typeof module !== "undefined") { module.exports = R1PRACTICE; }
if (typeof document !== "undefined" && document.querySelector) {
  if (document.readyState === "loading") { document.addEventListener("DOMContentLoaded", startNewSet); } else { startNewSet(); }
}
})(typeof window !== "undefined" ? window : globalThis);
