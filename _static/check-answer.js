/* Check your answer, in the page, offline, without a kernel (the book's own script).
 *
 * A practice page has, under each exercise statement, a form
 *   <form class="check-answer"> ... <input data-answer="KEY" data-decimals="D"> ... </form>
 * and, inside the exercise's solution (closed until the reader opens it),
 *   <span class="answer-key" hidden data-key="KEY" data-value="V"></span>.
 * A typed number x is right when |x - V| <= 0.5 * 10^-D (half a unit of the
 * last decimal asked; a tiny slack absorbs binary rounding of a value lying
 * exactly half-way); a <select>, or a box whose key is a word ("free",
 * "none"), is right when the choice or the typed word equals V. A right
 * answer ticks at once; a wrong one is marked when the reader leaves the box
 * or presses Enter. The answer itself is never written into the page.
 */
(function () {
  "use strict";

  var SLACK = 1e-9;  // relative to the tolerance: rounding only, never a digit

  function parseNumber(text) {
    // accept "1,5" and the Unicode minus sign; nothing but a plain number
    var t = String(text).trim().replace(/\u2212/g, "-").replace(/,/g, ".");
    if (!/^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$/.test(t)) { return null; }
    return parseFloat(t);
  }

  function keyOf(name) {
    var keys = document.querySelectorAll(".answer-key[data-key]");
    for (var i = 0; i < keys.length; i++) {
      if (keys[i].getAttribute("data-key") === name) { return keys[i].getAttribute("data-value"); }
    }
    return null;
  }

  function isRight(field) {
    var want = keyOf(field.getAttribute("data-answer"));
    if (want === null) { return null; }
    var typed = field.value.trim().toLowerCase();
    if (field.tagName === "SELECT" || parseNumber(want) === null) {
      return typed !== "" && typed === want.toLowerCase();   // a case, or a word ("free", "none")
    }
    var x = parseNumber(field.value);
    if (x === null) { return false; }
    var decimals = parseInt(field.getAttribute("data-decimals") || "0", 10);
    var tol = 0.5 * Math.pow(10, -decimals);
    return Math.abs(x - parseFloat(want)) <= tol * (1 + SLACK);
  }

  function show(field, final) {
    var verdict = field.parentNode.querySelector(".check-answer-verdict");
    var row = field.parentNode;
    row.classList.remove("right", "wrong");
    verdict.textContent = "";
    if (field.value.trim() === "") { return; }
    var ok = isRight(field);
    if (ok === null) { verdict.textContent = "(no answer key on this page)"; return; }
    if (ok) {
      row.classList.add("right");
      verdict.textContent = "\u2714 right";
    } else if (final) {
      row.classList.add("wrong");
      verdict.textContent = "\u2718 not this one";
    }
  }

  function setUp() {
    var fields = document.querySelectorAll("form.check-answer [data-answer]");
    for (var i = 0; i < fields.length; i++) {
      (function (field) {
        field.addEventListener("input", function () { show(field, field.tagName === "SELECT"); });
        field.addEventListener("change", function () { show(field, true); });
        field.addEventListener("keydown", function (ev) {
          if (ev.key === "Enter") { ev.preventDefault(); show(field, true); }
        });
      })(fields[i]);
    }
    var forms = document.querySelectorAll("form.check-answer");
    for (var j = 0; j < forms.length; j++) {
      forms[j].addEventListener("submit", function (ev) { ev.preventDefault(); });
    }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", setUp);
  } else {
    setUp();
  }
})();
