/* Check your answer, in the page, offline, without a kernel (the book's own script).
 *
 * A practice page has, under each exercise statement, a form
 *   <form class="check-answer" data-exercise="LABEL">(a note for a reader without JavaScript)</form>
 * and, inside the exercise's solution (closed until the reader opens it), its answer key
 *   <script type="application/json" class="answer-key" data-exercise="LABEL">{...}</script>,
 * written by robotics1.exam.grading.AnswerKey.to_json. This script builds the form's boxes from
 * the key's groups (R1CHECK.formHtml: a fieldset per group, <input data-answer="BOX"> per box,
 * its verdict and hint under it; the new-set page calls R1CHECK.attach with a key built in the
 * page), and interprets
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
    var period = cond.angle ? 2 * Math.PI : cond.period;   // an angle: 2 pi; degrees: 360
    if (period) { diff = diff - period * Math.floor(diff / period + 0.5); }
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

  // ------------------------------------------------------------ the form, from the key
  // Each group of the key (AnswerKey.to_json) is a fieldset: a matrix's entries as a grid (its
  // boxes have a cell), other boxes one per row with their label; a case is picked from a list.
  // Its verdict and hint go under it. Labels are Markdown with $math$, typeset by the page's MathJax.
  function escapeHtml(t) {
    return String(t).replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;").replace(/"/g, "&quot;");
  }
  function mathHtml(text) {
    var parts = escapeHtml(text).split("$"), out = "";
    for (var i = 0; i < parts.length; i++) {
      out += i % 2 === 0 ? parts[i] : '<span class="math notranslate nohighlight">\\(' + parts[i] + "\\)</span>";
    }
    return out;
  }
  function askedHtml(what) { return what ? ' <span class="check-answer-asked">(' + escapeHtml(what) + ")</span>" : ""; }
  var MARK = '<span class="check-answer-verdict" aria-hidden="true"></span>';
  function fieldHtml(ident, box, aria) {
    if (box.choices) {
      var opts = "";
      for (var i = 0; i < box.choices.length; i++) {
        opts += '<option value="' + escapeHtml(box.choices[i]) + '">' + escapeHtml(box.choices[i]) + "</option>";
      }
      return '<select id="in-' + ident + '" data-answer="' + box.key + '"' + aria + '><option value="">choose\u2026</option>'
             + opts + "</select>";
    }
    return '<input id="in-' + ident + '" type="text" inputmode="decimal" autocomplete="off" spellcheck="false" size="9" '
           + 'data-answer="' + box.key + '"' + aria + ">";
  }
  function groupHtml(label, group) {
    var legend, body = "", i, b;
    if (group.symbol) {
      var cols = 0, asks = {};
      for (i = 0; i < group.boxes.length; i++) {
        b = group.boxes[i];
        cols = Math.max(cols, b.cell[1]);
        asks[b.asked] = true;
        body += '<span class="check-answer-box">' + fieldHtml(label + "-" + b.key, b, ' aria-label="' + escapeHtml(group.name)
                + ", row " + b.cell[0] + ", column " + b.cell[1] + '"') + MARK + "</span>";
      }
      var asked = Object.keys(asks);
      legend = mathHtml("$" + group.symbol + "$") + ", every entry" + askedHtml(asked.length === 1 ? asked[0] : "");
      body = '<div class="check-answer-matrix" style="--cols: ' + cols + '">' + body + "</div>";
    } else {
      for (i = 0; i < group.boxes.length; i++) {
        b = group.boxes[i];
        var ident = label + "-" + b.key;
        body += '<div class="check-answer-box check-answer-row"><label for="in-' + ident + '">' + mathHtml(b.label)
                + askedHtml(b.asked) + "</label> " + fieldHtml(ident, b, "") + MARK + "</div>";
      }
      legend = mathHtml(group.title);
    }
    return '<fieldset class="check-answer-group" data-group="' + group.name + '"><legend>' + legend + "</legend>" + body
           + '<p class="check-answer-foot"><span class="check-answer-status" aria-live="polite"></span> '
           + '<span class="check-answer-hint" aria-live="polite"></span></p></fieldset>';
  }
  // The inner HTML of the form of exercise `label` (its title, then a fieldset per group).
  function formHtml(label, key) {
    var out = '<p class="check-answer-title">Check your answers</p>';
    for (var i = 0; i < key.groups.length; i++) { out += groupHtml(label, key.groups[i]); }
    return out;
  }

  // exposed for the tests (Node and the browser): the same functions the page uses
  // every condition holds for these values (box key -> number or word): robotics1.exam.grading's
  // rule for dropping a near miss that the answer itself meets
  function allHold(conditions, tols, values) {
    var held = score(conditions, tols, values).held;
    return held.length > 0 && allTrue(held);
  }
  var api = { parseTyped: parseTyped, gradeGroup: gradeGroup, formHtml: formHtml, mathHtml: mathHtml, allHold: allHold };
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
    el.setAttribute("data-hint", text);
    el.innerHTML = text ? mathHtml("Hint: " + text) : "";
    if (text && window.MathJax && window.MathJax.typesetPromise) {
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

  // The form's boxes built from the key, and each group's boxes checked as they are typed in.
  function attach(form, key) {
    form.innerHTML = formHtml(form.getAttribute("data-exercise"), key);
    form.addEventListener("submit", function (ev) { ev.preventDefault(); });
    var sets = form.querySelectorAll("fieldset[data-group]");
    for (var j = 0; j < sets.length; j++) {
      (function (fieldset, group) {
        var fields = fieldset.querySelectorAll("[data-answer]");
        for (var k = 0; k < fields.length; k++) {
          fields[k].addEventListener("input", function (ev) { show(form, fieldset, group, ev.target.tagName === "SELECT", key.marks); });
          fields[k].addEventListener("change", function () { show(form, fieldset, group, true, key.marks); });
          fields[k].addEventListener("keydown", function (ev) {
            if (ev.key === "Enter") { ev.preventDefault(); show(form, fieldset, group, true, key.marks); }
          });
        }
      })(sets[j], key.groups[j]);
    }
    var M = window.MathJax;
    if (M && M.startup && M.startup.promise && M.typesetPromise) {
      M.startup.promise.then(function () { return M.typesetPromise([form]); }).catch(function () {});
    }
  }
  api.attach = attach;

  function setUp() {
    var forms = document.querySelectorAll("form.check-answer");
    for (var i = 0; i < forms.length; i++) {
      var key = keyOf(forms[i].getAttribute("data-exercise"));
      if (key) { attach(forms[i], key); }     // the new-set page attaches its own, when a set is drawn
    }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", setUp);
  } else {
    setUp();
  }
})();
