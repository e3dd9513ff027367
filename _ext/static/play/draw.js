// The practice variants' data, drawn in the browser: R1DRAW.draw(seed) gives the same data (exact
// strings) and notes as `./run variant --seed N` (robotics1.variants.draw) on any machine.
//
// The generator is robotics1.exam.prng.Rng (xoshiro128** seeded by splitmix32; see that module's
// docstring for every step), written here on 32-bit unsigned integers (Math.imul, >>> 0) so
// that Python's integers and JavaScript's numbers compute the same draws. What is drawn (the
// grids, ranges, edge rate, notes, and the exact cos/sin/radius values the draws combine) is
// not typed here: it is the package's table, R1GEN.consts.DRAW (robotics1.jsgen.draw_tables).
// This file holds only the order of the draws, mirroring each exercise's `draw` (robotics1.exam.ex1
// ... ex5). tests/test_draw_js.py compares both, in Node, for hundreds of seeds.
(function (root) {
"use strict";

const SEED_LIMIT = 9007199254740992;   // 2**53: robotics1.exam.prng.SEED_LIMIT

function splitmix32(state) {           // [next state, output]
  state = (state + 0x9E3779B9) >>> 0;
  let z = state;
  z = Math.imul(z ^ (z >>> 16), 0x85EBCA6B) >>> 0;
  z = Math.imul(z ^ (z >>> 13), 0xC2B2AE35) >>> 0;
  return [state, (z ^ (z >>> 16)) >>> 0];
}
function rotl(x, k) { return ((x << k) | (x >>> (32 - k))) >>> 0; }

class Rng {
  constructor(seed) {
    if (!Number.isSafeInteger(seed) || seed < 0 || seed >= SEED_LIMIT) {
      throw new RangeError(`seed: expected an integer 0 <= seed < 2**53 (${SEED_LIMIT}), got ${seed}.`);
    }
    let lo = seed % 4294967296, hi = (Math.floor(seed / 4294967296) ^ 0xFFFFFFFF) >>> 0;
    const words = [];
    for (let i = 0; i < 4; i++) {
      let a, b;
      [lo, a] = splitmix32(lo);
      [hi, b] = splitmix32(hi);
      words.push((a ^ b) >>> 0);
    }
    this.s = words.some(w => w !== 0) ? words : [1, 0, 0, 0];
  }
  nextU32() {
    const s = this.s;
    const result = Math.imul(rotl(Math.imul(s[1], 5) >>> 0, 7), 9) >>> 0;
    const t = (s[1] << 9) >>> 0;
    s[2] = (s[2] ^ s[0]) >>> 0;
    s[3] = (s[3] ^ s[1]) >>> 0;
    s[1] = (s[1] ^ s[2]) >>> 0;
    s[0] = (s[0] ^ s[3]) >>> 0;
    s[2] = (s[2] ^ t) >>> 0;
    s[3] = rotl(s[3], 11);
    return result;
  }
  random() {
    const a = this.nextU32() >>> 5, b = this.nextU32() >>> 6;
    return (a * 67108864 + b) / 9007199254740992;
  }
  below(n) {
    if (!(n >= 1 && n <= 4294967296)) { throw new RangeError(`Expected a range of 1 to 2**32 integers, got ${n}.`); }
    const limit = 4294967296 - (4294967296 % n);
    for (;;) {
      const x = this.nextU32();
      if (x < limit) { return x % n; }
    }
  }
  integers(low, high, size) {
    if (high === undefined || high === null) { high = low; low = 0; }
    if (size !== undefined) { return Array.from({length: size}, () => low + this.below(high - low)); }
    return low + this.below(high - low);
  }
  choice(options, size, replace) {
    options = options.slice();
    const n = options.length;
    if (size === undefined) { return options[this.below(n)]; }
    if (replace !== false) { return Array.from({length: size}, () => options[this.below(n)]); }
    for (let i = 0; i < size; i++) {
      const j = i + this.below(n - i);
      [options[i], options[j]] = [options[j], options[i]];
    }
    return options.slice(0, size);
  }
}

// ---------------------------------------------------------------- exact values, as sympy prints them
function gcd(a, b) { a = Math.abs(a); b = Math.abs(b); while (b) { [a, b] = [b, a % b]; } return a; }
// a surd [p, q, r]: (p/q) sqrt(r), q > 0, r square-free, reduced
function surd(p, q, r) {
  if (q < 0) { p = -p; q = -q; }
  for (let s = 2; s * s <= r; s++) { while (r % (s * s) === 0) { r /= s * s; p *= s; } }
  if (p === 0) { return [0, 1, 1]; }
  const g = gcd(p, q);
  return [p / g, q / g, r];
}
function mul(a, b) { return surd(a[0] * b[0], a[1] * b[1], a[2] * b[2]); }
function rational(p, q) { return surd(p, q, 1); }
function add(a, b) {                   // rationals only
  if (a[2] !== 1 || b[2] !== 1) { throw new Error("add: expected rationals"); }
  return rational(a[0] * b[1] + b[0] * a[1], a[1] * b[1]);
}
function square(a) { return rational(a[0] * a[0] * a[2], a[1] * a[1]); }
function greater(a, b) { return a[0] * b[1] > b[0] * a[1]; }      // rationals, q > 0
// sympy's str(): "3/2", "-sqrt(3)/4", "3*sqrt(2)/8", "sqrt(6)"
function surdText([p, q, r]) {
  if (r === 1) { return q === 1 ? String(p) : `${p}/${q}`; }
  const head = p === 1 ? `sqrt(${r})` : p === -1 ? `-sqrt(${r})` : `${p}*sqrt(${r})`;
  return q === 1 ? head : `${head}/${q}`;
}
// sympy's str() of (p/q) pi: "0", "pi", "-pi/2", "7*pi/12", "3*pi"
function piText(p, q) {
  const [a, b] = rational(p, q);
  if (a === 0) { return "0"; }
  const head = a === 1 ? "pi" : a === -1 ? "-pi" : `${a}*pi`;
  return b === 1 ? head : `${head}/${b}`;
}
// robotics1.exam.spec.decimal_text: the shortest decimal of an exact rational (grids' values are
// short decimals between 1e-4 and 1e10, where Python's "%.10g" and JavaScript's String agree)
function decimalText([p, q, r]) {
  if (r !== 1) { throw new Error("decimalText: expected a rational"); }
  const x = p / q;
  if (x !== 0 && (Math.abs(x) < 1e-4 || Math.abs(x) >= 1e10)) { throw new RangeError(`decimalText: ${x} out of range`); }
  return String(x);
}
function parseDecimal(text) {          // "0.35" -> rational [7, 20, 1]
  const [int, frac = ""] = text.replace("-", "").split(".");
  const sign = text.startsWith("-") ? -1 : 1;
  return rational(sign * parseInt(int + frac, 10), 10 ** frac.length);
}
function mod(k, n) { return ((k % n) + n) % n; }

// ---------------------------------------------------------------- the draws, exercise by exercise
function gridValue(rng, g) {           // robotics1.exam.spec.Grid.draw, exact
  const n = rng.integers(0, g.count);
  return add(rational(g.lo[0], g.lo[1]), rational(n * g.step[0], g.step[1]));
}
function gridDraw(rng, g) { return decimalText(gridValue(rng, g)); }
function angleOnGrid(rng, spec, nonzero) {   // robotics1.exam.ex1.angle_on_grid
  for (;;) {
    const k = rng.integers(spec.lo, spec.hi);
    if (k || !nonzero) { return piText(k, spec.step); }
  }
}

function makeDraws(T) {
  function ex1(rng, edge) {
    const D = T.ex1;
    const axis = () => {
      for (;;) {
        const v = rng.integers(D.axis.lo, D.axis.hi, 3);
        if (v.some(c => c !== 0)) { return v.map(String).join(", "); }
      }
    };
    if (edge) {
      const which = D.edge_cases[rng.integers(D.edge_cases.length)];
      const gamma = angleOnGrid(rng, D.angle, true), theta = angleOnGrid(rng, D.theta, true);
      const sign = rng.choice([-1, 1]);
      const note = `edge case: ${which}`;
      if (which === "chi = 0") { return [{alpha: "0", beta: "0", gamma, axis: `0, ${sign}, 0`, theta}, note]; }
      if (which === "chi = pi") { return [{alpha: "0", beta: "pi", gamma, axis: `0, ${sign}, 0`, theta}, note]; }
      const alpha = angleOnGrid(rng, D.angle), beta = angleOnGrid(rng, D.angle), g = angleOnGrid(rng, D.angle);
      return [{alpha, beta, gamma: g, axis: axis(), theta: "pi"}, note];
    }
    const alpha = angleOnGrid(rng, D.angle), beta = angleOnGrid(rng, D.angle), gamma = angleOnGrid(rng, D.angle);
    const ax = axis();
    return [{alpha, beta, gamma, axis: ax, theta: angleOnGrid(rng, D.theta, true)}, null];
  }
  function ex2(rng, edge) {
    const G = T.grids.ex2, D = T.ex2;
    const h = gridDraw(rng, G.h), r = gridDraw(rng, G.r);
    let d;
    if (edge) { const [p, q] = parseDecimal(r); d = piText(p, 2 * q); } else { d = gridDraw(rng, G.d); }
    const vartheta = angleOnGrid(rng, D.turn, true), varphi = angleOnGrid(rng, D.turn, true);
    return [{h, r, d, vartheta, varphi}, edge ? D.edge_case : null];
  }
  function ex3(rng, edge) {
    const G = T.grids.ex3, D = T.ex3;
    const L = gridValue(rng, G.L);
    const q1m = gridValue(rng, G.q1_min), q2m = gridValue(rng, G.q2_min);
    const twoL = mul(L, rational(2, 1));
    const q1M = add(add(q1m, twoL), gridValue(rng, D.extra));
    const q2M = add(add(q2m, twoL), gridValue(rng, D.extra));
    let q3;
    if (edge) {
      q3 = D.exam_q3.slice();
    } else {
      const lo = rng.integers(D.q3_lo[0], D.q3_lo[1]);
      const span = rng.integers(D.q3_span[0], D.q3_span[1]);
      q3 = [piText(lo, D.q3_step), piText(lo + span, D.q3_step)];
    }
    return [{L: decimalText(L), q1_min: decimalText(q1m), q1_max: decimalText(q1M), q2_min: decimalText(q2m),
             q2_max: decimalText(q2M), q3_min: q3[0], q3_max: q3[1]}, edge ? D.edge_case : null];
  }
  function ex4(rng) {
    const G = T.grids.ex4, D = T.ex4, data = {};
    for (const key of T.keys.ex4) {
      data[key] = key === D.resolution_key ? rng.choice(D.resolutions) : gridDraw(rng, G[key]);
    }
    return [data, null];
  }
  function ex5Target(rng, kind, L) {     // robotics1.exam.ex5.draw_target
    const G = T.grids.ex5, D = T.ex5, cos4 = T.trig["4"].cos, sin4 = T.trig["4"].sin;
    const n = 2 * D.alpha_step;
    let k = rng.integers(D.alpha[0], D.alpha[1]);
    let c = mul(L, T.radius6[mod(k, n)]);
    const pz = gridDraw(rng, G.p_z);
    if (kind === "singular-infinite") {
      return {p_x: "0", p_y: "0", p_z: pz, alpha: piText(rng.choice([-1, 1]), 2)};
    }
    if (kind === "singular-single") {
      while (c[0] === 0) {
        k = rng.integers(D.alpha_near[0], D.alpha_near[1]);
        c = mul(L, T.radius6[mod(k, n)]);
      }
      const t = mod(rng.integers(D.turn[0], D.turn[1]), 2 * D.turn_step);
      return {p_x: surdText(mul(c, cos4[t])), p_y: surdText(mul(c, sin4[t])), p_z: pz, alpha: piText(k, D.alpha_step)};
    }
    if (kind === "none") {
      k = rng.integers(D.alpha_near[0], D.alpha_near[1]);
      c = mul(L, T.radius6[mod(k, n)]);
      const rho = mul(c, rational(rng.integers(D.fifths[0], D.fifths[1]), D.fifths[1]));
      const t = mod(rng.integers(D.turn[0], D.turn[1]), 2 * D.turn_step);
      return {p_x: surdText(mul(rho, cos4[t])), p_y: surdText(mul(rho, sin4[t])), p_z: pz, alpha: piText(k, D.alpha_step)};
    }
    const clearance = rational(D.clearance[0], D.clearance[1]);
    for (;;) {
      const px = gridValue(rng, G.p_x), py = gridValue(rng, G.p_y);
      const m = add(add(square(px), square(py)), mul(square(c), rational(-1, 1)));
      if (greater(m, clearance)) { return {p_x: decimalText(px), p_y: decimalText(py), p_z: pz, alpha: piText(k, D.alpha_step)}; }
    }
  }
  function ex5(rng) {
    const L = gridValue(rng, T.grids.ex5.L);
    const kinds = ["regular"].concat(rng.choice(T.ex5.others, 2, false));
    const targets = kinds.map(kind => ex5Target(rng, kind, L));
    return [{L: decimalText(L), targets}, "targets drawn as: " + kinds.join(", ")];
  }
  return {ex1, ex2, ex3, ex4, ex5};
}

// robotics1.variants.draw: the edge flags first, then each exercise's data
function draw(seed, tables) {
  const T = tables || root.R1GEN.consts.DRAW;
  const rng = new Rng(seed), draws = makeDraws(T);
  const edge = {};
  for (const ex of T.edge_exercises) { edge[ex] = rng.random() < T.edge_rate; }
  const data = {}, notes = {};
  for (const ex of T.exercises) {
    const [d, note] = draws[ex](rng, Boolean(edge[ex]));
    data[ex] = d;
    if (note) { notes[ex] = note; }
  }
  return {seed, data, notes};
}

// ---------------------------------------------------------------- the forms the variants draw
// One datum as drawn ("0.35", "3/2", "-7*pi/12", "3*sqrt(2)/8"), read once for its LaTeX here and
// its value (R1PRACTICE.value): {negative, coeff (its text, or undefined for 1), pi, radicand
// (of sqrt, or undefined), den (or undefined)}; null for any other form
const FORM = /^(-?)(?:(\d+(?:\.\d+)?)\*?)?(pi|sqrt\((\d+)\))?(?:\/(\d+))?$/;
function parseForm(text) {
  const m = FORM.exec(String(text).replace(/\s+/g, ""));
  if (!m || (m[2] === undefined && m[3] === undefined)) { return null; }
  return {negative: m[1] === "-", coeff: m[2], pi: m[3] === "pi", radicand: m[4], den: m[5]};
}

// ---------------------------------------------------------------- the statements
// robotics1.exam.text.datum_latex on the forms the variants draw: decimals as typed, k pi / n,
// k sqrt(m) / n and p / q as sympy's latex() writes them, a vector's components by commas
function datumLatex(text) {
  text = String(text).trim();
  if (text.includes(",")) { return text.split(",").map(datumLatex).join(", "); }
  const f = parseForm(text);
  if (!f) { throw new Error(`datumLatex: expected a decimal, k*pi/n, k*sqrt(m)/n or p/q, got "${text}".`); }
  if (!f.pi && f.radicand === undefined && f.den === undefined) { return text; }   // a decimal, as typed
  const symbol = f.pi ? "\\pi" : f.radicand !== undefined ? `\\sqrt{${f.radicand}}` : null;
  const top = symbol === null ? f.coeff : f.coeff === undefined ? symbol : `${f.coeff} ${symbol}`;
  const body = f.den === undefined ? top : `\\frac{${top}}{${f.den}}`;
  return f.negative ? `- ${body}` : body;
}
// robotics1.exam.text.fill: <<name>> replaced by fields[name]
function fill(template, fields) {
  return template.replace(/<<(\w+)>>/g, (_, k) => {
    if (!(k in fields)) { throw new Error(`fill: expected a value for <<${k}>>`); }
    return String(fields[k]);
  });
}
function latexFields(d) {             // robotics1.exam.text.statement_fields
  const out = {};
  for (const [k, v] of Object.entries(d)) { if (typeof v !== "object") { out[k] = datumLatex(v); } }
  return out;
}
// each exercise's statement of the variant (robotics1.exam.spec.Exercise.statement_of), Markdown with $math$
function statements(variant, tables) {
  const T = tables || root.R1GEN.consts.DRAW, out = {};
  for (const ex of T.exercises) {
    const d = variant.data[ex], fields = latexFields(d);
    if (d.targets) {
      fields.targets = d.targets.map((t, k) => fill(T.target_statement, {k: k + 1, ...latexFields(t)})).join(", ");
    }
    out[ex] = fill(T.statements[ex], fields);
  }
  return out;
}

const R1DRAW = {Rng, draw, SEED_LIMIT, surdText, piText, parseForm, datumLatex, statements, fill};
root.R1DRAW = R1DRAW;
if (typeof module !== "undefined") { module.exports = R1DRAW; }
})(typeof window !== "undefined" ? window : globalThis);
