/* Check your answer, in the page, offline, without a kernel (the book's own script).
 *
 * A practice page has, under each exercise statement, a form
 *   <form class="check-answer" data-exercise="LABEL"> ... <fieldset data-group="NAME"> ...
 *     <input data-answer="BOX"> ... <p class="check-answer-hint"></p></fieldset> ... </form>
 * and, inside the exercise's solution (closed until the reader opens it), its answer key
 *   <script type="application/json" class="answer-key" data-exercise="LABEL">{...}</script>,
 * written by robotics1.exam.grading.AnswerKey.to_json. This script only interprets
 * that table, by the rules of robotics1.exam.grading (grade_group), step for step,
 * so that the page and the package give the same verdicts (tests/test_grading.py
 * runs both on the same inputs): a group of boxes is right when one of its right
 * alternatives holds; a condition is one box's value, a word, or a linear
 * combination of boxes, angles modulo 2 pi, within half a unit of the last
 * decimal asked (the tolerances are in the key); a wrong group is matched
 * against its near misses, whose hint is shown. A right box ticks at once; a
 * wrong one is marked when the reader leaves it or presses Enter. No answer
 * is ever written into the page.
 */
(function () {
  "use strict";

  var SLACK = 1e-9;  // as robotics1.exam.grading.SLACK: rounding only, never a digit
  var NUMBER = /^[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?$/;
  var SPACE = /^[ \t\n\r\f\v\u00a0]+|[ \t\n\r\f\v\u00a0]+$/g;   // as grading._SPACE

  function parseTyped(text) {
    // as grading.parse_typed: null (empty), a number ("1,5" and the Unicode minus), or a lower-case word
    var t = String(text).replace(SPACE, "").replace(/\u2212/g, "-").replace(/,/g, ".");
    if (t === "") { return null; }
    if (NUMBER.test(t)) { return parseFloat(t); }
    return t.toLowerCase();
  }

  function holds(cond, tols, values) {
    var i, v, vals = [];
    for (i = 0; i < cond.terms.length; i++) {
      v = values[cond.terms[i][0]];
      if (v === null || v === undefined) { return null; }
      vals.push(v);
    }
    if (typeof cond.value === "string") { return vals[0] === cond.value; }
    for (i = 0; i < vals.length; i++) { if (typeof vals[i] === "string") { return false; } }
    var total = 0.0, tol = 0.0;
    for (i = 0; i < cond.terms.length; i++) {
      total += cond.terms[i][1] * vals[i];
      tol += Math.abs(cond.terms[i][1]) * tols[cond.terms[i][0]];
    }
    if (cond.tol !== undefined) { tol = cond.tol; }
    var diff = total - cond.value;
    if (!isFinite(diff)) { return false; }   // "1e999" typed: never right
    if (cond.angle) { diff = diff - 2 * Math.PI * Math.floor(diff / (2 * Math.PI) + 0.5); }
    return Math.abs(diff) <= tol * (1 + SLACK);
  }

  function score(conditions, tols, values) {
    var held = [], ok = true, count = 0;
    for (var i = 0; i < conditions.length; i++) {
      var h = holds(conditions[i], tols, values);
      held.push(h);
      if (h === false) { ok = false; }
      if (h === true) { count++; }
    }
    return { ok: ok, count: count, held: held };
  }

  function allTrue(held) {
    for (var i = 0; i < held.length; i++) { if (held[i] !== true) { return false; } }
    return true;
  }

  // One group's verdict: {status, boxes, hint}, as grading.grade_group.
  function gradeGroup(group, typed) {
    var keys = Object.keys(group.tols), values = {}, filled = 0, i, j;
    for (i = 0; i < keys.length; i++) {
      values[keys[i]] = typed[keys[i]] === undefined ? null : parseTyped(typed[keys[i]]);
      if (values[keys[i]] !== null) { filled++; }
    }
    var boxes = {};
    if (filled === 0) {
      for (i = 0; i < keys.length; i++) { boxes[keys[i]] = "empty"; }
      return { status: "empty", boxes: boxes, hint: "" };
    }
    var best = null, bestScore = null, right = false;
    for (i = 0; i < group.right.length; i++) {
      var s = score(group.right[i], group.tols, values);
      if (best === null || (s.ok && !bestScore.ok) || (s.ok === bestScore.ok && s.count > bestScore.count)) {
        best = group.right[i]; bestScore = s;
      }
      if (allTrue(s.held)) { right = true; }
    }
    var anyWrong = false;
    for (i = 0; i < keys.length; i++) {
      var k = keys[i];
      if (values[k] === null) { boxes[k] = "empty"; continue; }
      var decided = [];
      for (j = 0; j < best.length; j++) {
        var inside = false;
        for (var t = 0; t < best[j].terms.length; t++) { if (best[j].terms[t][0] === k) { inside = true; } }
        if (inside && bestScore.held[j] !== null) { decided.push(bestScore.held[j]); }
      }
      if (decided.length === 0) { boxes[k] = "pending"; }
      else if (allTrue(decided)) { boxes[k] = "right"; }
      else { boxes[k] = "wrong"; anyWrong = true; }
    }
    var hint = "";
    if (!right) {
      for (i = 0; i < group.misses.length; i++) {
        var held = score(group.misses[i].conditions, group.tols, values).held;
        if (held.length && allTrue(held)) { hint = group.misses[i].hint; break; }
      }
    }
    var status = right ? "right" : ((filled === keys.length || anyWrong) ? "wrong" : "incomplete");
    return { status: status, boxes: boxes, hint: hint };
  }

  // exposed for the tests (Node and the browser): the same function the page uses
  var api = { parseTyped: parseTyped, gradeGroup: gradeGroup };
  if (typeof module !== "undefined" && module.exports) { module.exports = api; }
  if (typeof window === "undefined") { return; }
  window.R1CHECK = api;

  function keyOf(exercise) {
    var node = document.querySelector('script.answer-key[data-exercise="' + exercise + '"]');
    return node ? JSON.parse(node.textContent) : null;
  }

  // A hint's text, its $math$ typeset by the page's MathJax (loaded by the page itself; plain
  // TeX stays readable if it is not there). data-hint keeps the text as the key has it.
  function setHint(el, text) {
    el.textContent = "";
    el.setAttribute("data-hint", text);
    if (!text) { return; }
    var parts = ("Hint: " + text).split("$");
    for (var i = 0; i < parts.length; i++) {
      if (i % 2 === 0) { el.appendChild(document.createTextNode(parts[i])); continue; }
      var span = document.createElement("span");
      span.className = "math notranslate nohighlight";
      span.textContent = "\\(" + parts[i] + "\\)";
      el.appendChild(span);
    }
    if (window.MathJax && window.MathJax.typesetPromise) {
      window.MathJax.typesetPromise([el]).catch(function () {});
    }
  }

  // The verdict words come with the key (robotics1.exam.grading.MARKS): "✔ right", "✘ not this
  // one"; a box shows the mark alone.
  function show(form, fieldset, group, final, marks) {
    var fields = fieldset.querySelectorAll("[data-answer]"), typed = {}, i;
    for (i = 0; i < fields.length; i++) { typed[fields[i].getAttribute("data-answer")] = fields[i].value; }
    var verdict = gradeGroup(group, typed);
    for (i = 0; i < fields.length; i++) {
      var f = fields[i], cell = f.closest(".check-answer-box");
      var mark = cell.querySelector(".check-answer-verdict");
      var state = verdict.boxes[f.getAttribute("data-answer")];
      var isFinal = final || f.tagName === "SELECT";
      cell.classList.remove("right", "wrong");
      mark.textContent = "";
      if (state === "right") { cell.classList.add("right"); mark.textContent = marks.right.split(" ")[0]; }
      else if (state === "wrong" && isFinal) { cell.classList.add("wrong"); mark.textContent = marks.wrong.split(" ")[0]; }
    }
    var status = fieldset.querySelector(".check-answer-status");
    var hint = fieldset.querySelector(".check-answer-hint");
    fieldset.classList.remove("right", "wrong");
    status.textContent = "";
    setHint(hint, "");
    if (verdict.status === "right") {
      fieldset.classList.add("right"); status.textContent = marks.right;
    } else if (verdict.status === "wrong" && final) {
      fieldset.classList.add("wrong"); status.textContent = marks.wrong;
      if (verdict.hint) { setHint(hint, verdict.hint); }
    }
  }

  function setUp() {
    var forms = document.querySelectorAll("form.check-answer");
    for (var i = 0; i < forms.length; i++) {
      (function (form) {
        form.addEventListener("submit", function (ev) { ev.preventDefault(); });
        var key = keyOf(form.getAttribute("data-exercise"));
        var sets = form.querySelectorAll("fieldset[data-group]");
        for (var j = 0; j < sets.length; j++) {
          (function (fieldset) {
            var group = null;
            if (key) {
              for (var g = 0; g < key.groups.length; g++) {
                if (key.groups[g].name === fieldset.getAttribute("data-group")) { group = key.groups[g]; }
              }
            }
            var fields = fieldset.querySelectorAll("[data-answer]");
            if (!group) {
              fieldset.querySelector(".check-answer-status").textContent = "(no answer key on this page)";
              return;
            }
            for (var k = 0; k < fields.length; k++) {
              fields[k].addEventListener("input", function (ev) { show(form, fieldset, group, ev.target.tagName === "SELECT", key.marks); });
              fields[k].addEventListener("change", function () { show(form, fieldset, group, true, key.marks); });
              fields[k].addEventListener("keydown", function (ev) {
                if (ev.key === "Enter") { ev.preventDefault(); show(form, fieldset, group, true, key.marks); }
              });
            }
          })(sets[j]);
        }
      })(forms[i]);
    }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", setUp);
  } else {
    setUp();
  }
})();
